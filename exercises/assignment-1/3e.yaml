id: 3e
title: Camera to image coordinates
topic: general camera model
points: 2
kind: camera_to_image
prompt: |
  There are $k_u$ pixels per mm in the $x$ direction and $k_v$ pixels per mm in the $y$
  direction, and the optical centre of the camera is translated by $(u_0, v_0) = ({{u0}}, {{v0}})$
  pixels. Write the transformation matrix that converts camera coordinates to image coordinates.

  Write the 3x3 matrix as a list of rows, with its bottom-right entry 1; use `k_u` and `k_v`
  (or `ku`, `kv`).
symbols:
  k_u: []
  k_v: []
params:
  k_u: k_u
  k_v: k_v
  u0: 512
  v0: 512
answer:
  type: matrix
mistakes:
  - name: pixel_size_inverted
    formula: [["1/k_u", 0, "u0"], [0, "1/k_v", "v0"], [0, 0, 1]]
    credit: 0.5
    feedback: >-
      k_u and k_v are pixels per mm, so a length in mm times k_u is a length in pixels. Use k_u
      and k_v, not their inverses (those convert pixels to mm).
  - name: translation_negated
    formula: [["k_u", 0, "-u0"], [0, "k_v", "-v0"], [0, 0, 1]]
    credit: 0.5
    feedback: >-
      The optical centre lies at (u0, v0) in the image, so camera coordinates are shifted by
      +u0 and +v0 after scaling. −u0, −v0 converts image to camera coordinates.
variants:
  draw:
    u0: {choices: [240, 320, 400, 512, 640]}
    v0: {choices: [240, 320, 400, 512]}
