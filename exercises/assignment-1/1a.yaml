id: 1a
title: Projecting a point with a pinhole camera
topic: geometric image formation
points: 2
kind: pinhole_projection
prompt: |
  Let $f = {{f}}$ be the focal length of a camera and $P = {{P}}$ a world point. Find the
  coordinates of the image point $p$ when projecting $P$ onto the image. The projection is done
  in the camera coordinate system, so no transformation is needed. Use the course's model, with
  the image plane at distance $f$ in front of the centre of projection.

  Write the point as `[x, y]`.
params:
  f: 10
  P: [3, 2, 1]
  plane: front
answer:
  type: vector
mistakes:
  - name: image_plane_behind
    params: {plane: behind}
    credit: 0.5
    feedback: >-
      You projected onto an image plane behind the centre of projection, which turns the image
      upside down and flips both signs: x = -fX/Z. The course's model puts the image plane in
      front of the centre of projection, where x = fX/Z and y = fY/Z.
  - name: focal_length_forgotten
    formula: ["X/Z", "Y/Z"]
    credit: 0
    feedback: >-
      You divided by the depth but did not scale by the focal length. The image point is
      (fX/Z, fY/Z): the image grows with f.
variants:
  draw:
    f: {range: [2, 20]}
    P: {entries: [{range: [-6, 6]}, {range: [-6, 6]}, {range: [1, 8]}]}
  constraints:
    - nonzero: "X^2 + Y^2"   # at (0, 0, Z) both models give the origin and the mistake is invisible
