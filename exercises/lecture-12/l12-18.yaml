id: l12-18
title: The location and orientation of a camera from its matrix
topic: camera calibration
points: 3
kind: camera_location
prompt: |
  A calibration gave the camera matrix (rows $a_1$, $a_2$, $a_4$ of the lecture's $A$, known up
  to scale)
  $$M = {{M}}.$$
  The world origin is in the picture, so it lies in front of the camera.

  - `centre`: where is the camera? Every back-projected ray passes through the camera centre,
    so it is the point where they meet: the null space of $M$, $M\,(X, Y, Z, 1)^T = 0$. Write
    `[X, Y, Z]`.
  - `facing`: as a point approaches the plane of the lens its image goes to infinity, $c_{h4} = 0$:
    $a_{41} X + a_{42} Y + a_{43} Z + a_{44} = 0$. The normal of this plane is the camera's viewing
    direction, up to its sign, since $M$ is known only up to scale. Give the normal that points the
    way the camera looks, to the side of the plane where the world origin is (any positive
    multiple of it).
params:
  M: [[1920, -1440, 960, -792000], [1440, 720, -1080, -756000], [1, -2, -2, -2700]]
  visible: [0, 0, 0]
answer:
  parts:
    centre: {type: vector, label: the camera centre}
    facing: {type: direction, oriented: true, label: "the normal of c_h4 = 0, pointing where the camera looks"}
mistakes:
  - name: centre_given_as_translation
    part: centre
    # T of M = γ M_int [R | T] with the world origin in front (T_z > 0), by the steps of l12-19
    formula: ["a44/abs(a44)*((a11*a41 + a12*a42 + a13*a43)*a44/(a41^2 + a42^2 + a43^2) - a14)/sqrt(a11^2 + a12^2 + a13^2 - (a11*a41 + a12*a42 + a13*a43)^2/(a41^2 + a42^2 + a43^2))",
              "a44/abs(a44)*((a21*a41 + a22*a42 + a23*a43)*a44/(a41^2 + a42^2 + a43^2) - a24)/sqrt(a21^2 + a22^2 + a23^2 - (a21*a41 + a22*a42 + a23*a43)^2/(a41^2 + a42^2 + a43^2))",
              "abs(a44)/sqrt(a41^2 + a42^2 + a43^2)"]
    credit: 0
    feedback: >-
      That is the translation T of M = M_int [R | T]: the world origin in camera
      coordinates. The camera centre is where M (X, Y, Z, 1) = 0, which is C = −Rᵀ T.
  - name: fourth_column
    part: centre
    formula: ["a14/a44", "a24/a44", "1"]
    credit: 0
    feedback: >-
      The last column of M is the image of the world origin, not the camera. Solve M (X, Y, Z, 1) = 0.
  - name: facing_backwards
    part: facing
    # the normal pointing away from the world origin, which is in front (the origin's ch4 is a44)
    formula: ["-a44/abs(a44)*a41", "-a44/abs(a44)*a42", "-a44/abs(a44)*a43"]
    credit: 0.25
    feedback: >-
      That is the right normal with the wrong sign: it points behind the camera. M is known only up
      to scale, so (a41, a42, a43) may point either way; a point in front of the camera has
      ch4 > 0 when the normal points at it. The world origin is in front and its ch4 is a44, so take
      (a41, a42, a43) as given when a44 > 0 and negate it when a44 < 0.
  - name: first_row_as_normal
    part: facing
    formula: [a11, a12, a13]
    credit: 0
    feedback: >-
      The image goes to infinity where ch4 = 0, and ch4 comes from the last row: the normal is
      ±(a41, a42, a43).
variants:
  draw:
    # four consistent cameras γ M_int [R | T] (γ = ±3, R in thirds, T in multiples of 30), so every
    # step comes out exact: the printed one (f = 800, 600; o = 320, 240; T = (30, −60, 900); γ = −3),
    # (800, 800; 400, 300; (−60, 30, 1200); 3), (640, 480; 320, 240; (90, 60, 600); −3) and
    # (1000, 900; 512, 384; (−30, −90, 1500); 3)
    M: {choices: [[[1920, -1440, 960, -792000], [1440, 720, -1080, -756000], [1, -2, -2, -2700]],
                  [[-800, -2000, 1600, 1584000], [1400, -1900, -1000, 1008000], [2, -1, 2, 3600]],
                  [[1600, -640, -1280, -403200], [1200, 960, 480, -345600], [1, 2, -2, -1800]],
                  [[-2024, -2512, -976, 2394000], [1032, -2184, 1668, 1971000], [-2, -1, 2, 4500]]]}
