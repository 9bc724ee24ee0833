id: l12-10
title: The camera model as a chain of transformations
topic: perspective projection
points: 3
kind: camera_chain
prompt: |
  As in the lecture, the camera starts at the world origin and is then moved: its gimbal to
  $G_0 = (X_0, Y_0, Z_0) = (1, 2, 0)$, panned about $z$ by $\theta = 90°$, tilted about $x$ by
  $\alpha = 90°$ (both counter-clockwise), and its image plane is offset from the gimbal by
  $r = (r_1, r_2, r_3) = (0, 0, 1)$. Moving the camera is moving the world the opposite way, so a
  world point $W_h$ is imaged by
  $C_h = P\,C\,R_\alpha\,R_\theta\,G\,W_h$ with the $4 \times 4$ matrices

  - $G$: translation by $-G_0$; $C$: translation by $-r$;
  - $R_\theta$ = the rotation about $z$ by $-\theta$: rows $(\cos\theta, \sin\theta, 0, 0)$, $(-\sin\theta, \cos\theta, 0, 0)$, $(0, 0, 1, 0)$, $(0, 0, 0, 1)$;
  - $R_\alpha$ = the rotation about $x$ by $-\alpha$: rows $(1, 0, 0, 0)$, $(0, \cos\alpha, \sin\alpha, 0)$, $(0, -\sin\alpha, \cos\alpha, 0)$, $(0, 0, 0, 1)$;
  - $P$: the perspective matrix with last row $(0, 0, -1/f, 1)$, here $f = 2$.

  For the world point $W = (5, 5, 3)$ give `homogeneous`, the four entries of $C_h$ (any nonzero
  multiple), and `image`, the image point $(c_{h1}/c_{h4},\ c_{h2}/c_{h4})$.
params:
  G: [1, 2, 0]
  theta: 90
  alpha: 90
  C: [0, 0, 1]
  f: 2
  P: [5, 5, 3]
answer:
  parts:
    homogeneous: {type: homogeneous, label: C_h}
    image: {type: vector, label: "the image point (x, y)"}
mistakes:
  - name: object_rotated_not_camera
    part: image
    params: {theta: -90, alpha: -90}
    credit: 0.25
    feedback: >-
      You rotated the world by +θ and +α, which turns the object, not the camera (your rotation
      matrices are transposed). Turning the camera counter-clockwise turns the world clockwise
      relative to it: R_θ and R_α are the inverse rotations.
  - name: translations_not_inverted
    part: image
    params: {G: [-1, -2, 0], C: [0, 0, -1]}
    credit: 0.25
    feedback: >-
      Moving the camera to G₀ moves the world by −G₀ relative to it: G translates by
      (−X₀, −Y₀, −Z₀) and C by (−r₁, −r₂, −r₃).
  - name: rotations_in_wrong_order
    part: image
    answer: [1, -4/3]
    credit: 0.25
    feedback: >-
      You tilted before panning (R_θ R_α instead of R_α R_θ). The matrices act right to left in
      the order the camera was moved: G first, then R_θ, then R_α, then C, then P.
