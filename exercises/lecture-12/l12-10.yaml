id: l12-10
title: The camera model as a chain of transformations
topic: perspective projection
points: 3
kind: camera_chain
prompt: |
  As in the lecture, the camera starts at the world origin and is then moved: its gimbal to
  $G_0 = (X_0, Y_0, Z_0) = {{G}}$, panned about $z$ by $\theta = {{theta}}°$, tilted about $x$ by
  $\alpha = {{alpha}}°$ (both counter-clockwise; a negative angle turns clockwise), and its image
  plane is offset from the gimbal by $r = (r_1, r_2, r_3) = {{C}}$. Moving the camera is moving the world the opposite way, so a
  world point $W_h$ is imaged by
  $C_h = P\,C\,R_\alpha\,R_\theta\,G\,W_h$ with the $4 \times 4$ matrices

  - $G$: translation by $-G_0$; $C$: translation by $-r$;
  - $R_\theta$ = the rotation about $z$ by $-\theta$: rows $(\cos\theta, \sin\theta, 0, 0)$, $(-\sin\theta, \cos\theta, 0, 0)$, $(0, 0, 1, 0)$, $(0, 0, 0, 1)$;
  - $R_\alpha$ = the rotation about $x$ by $-\alpha$: rows $(1, 0, 0, 0)$, $(0, \cos\alpha, \sin\alpha, 0)$, $(0, -\sin\alpha, \cos\alpha, 0)$, $(0, 0, 0, 1)$;
  - $P$: the perspective matrix with last row $(0, 0, -1/f, 1)$, here $f = {{f}}$.

  For the world point $W = {{P}}$ give `homogeneous`, the four entries of $C_h$ (any nonzero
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
    image: {type: vector, label: "the image point (x, y)", uses: [homogeneous]}
mistakes:
  - name: object_rotated_not_camera
    part: image
    params: {theta: "-theta", alpha: "-alpha"}
    credit: 0.25
    feedback: >-
      You rotated the world by +θ and +α, which turns the object, not the camera (your rotation
      matrices are transposed). Turning the camera counter-clockwise turns the world clockwise
      relative to it: R_θ and R_α are the inverse rotations.
  - name: translations_not_inverted
    part: image
    params: {G: ["-G1", "-G2", "-G3"], C: ["-C1", "-C2", "-C3"]}
    credit: 0.25
    feedback: >-
      Moving the camera to G₀ moves the world by −G₀ relative to it: G translates by
      (−X₀, −Y₀, −Z₀) and C by (−r₁, −r₂, −r₃).
  - name: rotations_in_wrong_order
    part: image
    # C_h = P C R_θ R_α G W_h: the tilt R_α applied before the pan R_θ
    formula: ["(cos(theta*pi/180)*(P1 - G1) + sin(theta*pi/180)*(cos(alpha*pi/180)*(P2 - G2) + sin(alpha*pi/180)*(P3 - G3)) - C1)/(1 - ((-sin(alpha*pi/180)*(P2 - G2) + cos(alpha*pi/180)*(P3 - G3)) - C3)/f)",
              "(-sin(theta*pi/180)*(P1 - G1) + cos(theta*pi/180)*(cos(alpha*pi/180)*(P2 - G2) + sin(alpha*pi/180)*(P3 - G3)) - C2)/(1 - ((-sin(alpha*pi/180)*(P2 - G2) + cos(alpha*pi/180)*(P3 - G3)) - C3)/f)"]
    credit: 0.25
    feedback: >-
      You tilted before panning (R_θ R_α instead of R_α R_θ). The matrices act right to left in
      the order the camera was moved: G first, then R_θ, then R_α, then C, then P.
  - name: divided_by_ch3
    part: image
    formula: ["ch1/ch3", "ch2/ch3"]
    credit: 0
    feedback: >-
      You divided by the third entry of C_h. Its fourth entry is the homogeneous scale: the image
      point is (c_h1/c_h4, c_h2/c_h4), and c_h3 carries no image information.
variants:
  draw:
    G: {entries: [{range: [-3, 3]}, {range: [-3, 3]}, {range: [0, 2]}]}
    theta: {choices: [90, -90, 180]}
    alpha: {choices: [90, -90]}
    C: {entries: [0, 0, {range: [1, 3]}]}
    f: {range: [1, 4]}
    P: {entries: [{range: [-6, 6]}, {range: [-6, 6]}, {range: [0, 6]}]}
  constraints:
    - nonzero: "G1^2 + G2^2 + G3^2"   # with G₀ = 0, translations_not_inverted would differ from the key only through r
    # object_rotated_not_camera: its image must be defined (ch4 ≠ 0) and differ from the key (in x, for a short formula)
    - nonzero: "(f - (-(-sin(alpha*pi/180))*(-(-sin(theta*pi/180))*(P1 - G1) + cos(theta*pi/180)*(P2 - G2)) + cos(alpha*pi/180)*(P3 - G3) - C3))"
    - nonzero: "((cos(theta*pi/180)*(P1 - G1) + sin(theta*pi/180)*(P2 - G2)) - C1)*(f - (-(-sin(alpha*pi/180))*(-(-sin(theta*pi/180))*(P1 - G1) + cos(theta*pi/180)*(P2 - G2)) + cos(alpha*pi/180)*(P3 - G3) - C3)) - ((cos(theta*pi/180)*(P1 - G1) + (-sin(theta*pi/180))*(P2 - G2)) - C1)*(f - (-sin(alpha*pi/180)*(-sin(theta*pi/180)*(P1 - G1) + cos(theta*pi/180)*(P2 - G2)) + cos(alpha*pi/180)*(P3 - G3) - C3))"
    # translations_not_inverted: its image must be defined (ch4 ≠ 0) and differ from the key (in x, for a short formula)
    - nonzero: "(f - (-sin(alpha*pi/180)*(-sin(theta*pi/180)*(P1 + G1) + cos(theta*pi/180)*(P2 + G2)) + cos(alpha*pi/180)*(P3 + G3) + C3))"
    - nonzero: "((cos(theta*pi/180)*(P1 - G1) + sin(theta*pi/180)*(P2 - G2)) - C1)*(f - (-sin(alpha*pi/180)*(-sin(theta*pi/180)*(P1 + G1) + cos(theta*pi/180)*(P2 + G2)) + cos(alpha*pi/180)*(P3 + G3) + C3)) - ((cos(theta*pi/180)*(P1 + G1) + sin(theta*pi/180)*(P2 + G2)) + C1)*(f - (-sin(alpha*pi/180)*(-sin(theta*pi/180)*(P1 - G1) + cos(theta*pi/180)*(P2 - G2)) + cos(alpha*pi/180)*(P3 - G3) - C3))"
    # rotations_in_wrong_order: its image must be defined (ch4 ≠ 0) and differ from the key (in x, for a short formula)
    - nonzero: "(f - ((-sin(alpha*pi/180)*(P2 - G2) + cos(alpha*pi/180)*(P3 - G3)) - C3))"
    - nonzero: "((cos(theta*pi/180)*(P1 - G1) + sin(theta*pi/180)*(P2 - G2)) - C1)*(f - ((-sin(alpha*pi/180)*(P2 - G2) + cos(alpha*pi/180)*(P3 - G3)) - C3)) - (cos(theta*pi/180)*(P1 - G1) + sin(theta*pi/180)*(cos(alpha*pi/180)*(P2 - G2) + sin(alpha*pi/180)*(P3 - G3)) - C1)*(f - (-sin(alpha*pi/180)*(-sin(theta*pi/180)*(P1 - G1) + cos(theta*pi/180)*(P2 - G2)) + cos(alpha*pi/180)*(P3 - G3) - C3))"
