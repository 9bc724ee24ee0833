id: l12-18
title: The location and orientation of a camera from its matrix
topic: camera calibration
points: 3
kind: camera_location
prompt: |
  A calibration gave the camera matrix (rows $a_1$, $a_2$, $a_4$ of the lecture's $A$, known up
  to scale)
  $$M = \begin{bmatrix} 1920 & -1440 & 960 & -792000 \\ 1440 & 720 & -1080 & -756000 \\ 1 & -2 & -2 & -2700 \end{bmatrix}.$$

  - `centre`: where is the camera? Every back-projected ray passes through the camera centre,
    so it is the point where they meet: the null space of $M$, $M\,(X, Y, Z, 1)^T = 0$. Write
    `[X, Y, Z]`.
  - `normal`: as a point approaches the plane of the lens its image goes to infinity, $c_{h4} = 0$:
    $a_{41} X + a_{42} Y + a_{43} Z + a_{44} = 0$. Give the normal of this plane, the direction the
    camera faces (any nonzero multiple).
params:
  M: [[1920, -1440, 960, -792000], [1440, 720, -1080, -756000], [1, -2, -2, -2700]]
  visible: [0, 0, 0]
answer:
  parts:
    centre: {type: vector, label: the camera centre}
    normal: {type: direction, label: "the normal of c_h4 = 0"}
mistakes:
  - name: centre_given_as_translation
    part: centre
    answer: [30, -60, 900]
    credit: 0
    feedback: >-
      (30, −60, 900) is the translation T of M = M_int [R | T]: the world origin in camera
      coordinates. The camera centre is where M (X, Y, Z, 1) = 0, which is C = −Rᵀ T.
  - name: fourth_column
    part: centre
    formula: ["a14/a44", "a24/a44", "1"]
    credit: 0
    feedback: >-
      The last column of M is the image of the world origin, not the camera. Solve M (X, Y, Z, 1) = 0.
  - name: first_row_as_normal
    part: normal
    formula: [a11, a12, a13]
    credit: 0
    feedback: >-
      The image goes to infinity where ch4 = 0, and ch4 comes from the last row: the normal is
      (a41, a42, a43).
