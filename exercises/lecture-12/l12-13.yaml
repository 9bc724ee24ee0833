id: l12-13
title: Calibrating a camera from the corners of a cube
topic: camera calibration
points: 3
kind: dlt_calibration
prompt: |
  The eight corners of the unit cube, $X, Y, Z \in \{0, 1\}$, are photographed at these image
  points (measured exactly):

  | world $(X, Y, Z)$ | image $(x, y)$ | world $(X, Y, Z)$ | image $(x, y)$ |
  |---|---|---|---|
  | (0, 0, 0) | (1, 1) | (0, 0, 1) | (1/2, 1/2) |
  | (1, 0, 0) | (3, 1) | (1, 0, 1) | (3/2, 1/2) |
  | (0, 1, 0) | (1, 3) | (0, 1, 1) | (1/2, 3/2) |
  | (1, 1, 0) | (3, 3) | (1, 1, 1) | (3/2, 3/2) |

  Calibrate the camera as in the lecture: the $3 \times 4$ matrix of rows
  $(a_{11} \dots a_{14})$, $(a_{21} \dots a_{24})$, $(a_{41} \dots a_{44})$ with
  $x = c_{h1}/c_{h4}$, $y = c_{h2}/c_{h4}$. The data determine it only up to a nonzero scale, so
  any multiple is accepted. Write it as a list of rows.
params:
  world: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0, 0, 1], [1, 0, 1], [0, 1, 1], [1, 1, 1]]
  image: [[1, 1], [3, 1], [1, 3], [3, 3], [1/2, 1/2], [3/2, 1/2], [1/2, 3/2], [3/2, 3/2]]
answer:
  type: matrix
  up_to_scale: true
mistakes:
  - name: a44_forgotten
    formula: [[a11, a12, a13, a14], [a21, a22, a23, a24], [a41, a42, a43, 0]]
    credit: 0.25
    feedback: >-
      You solved for the 11 unknowns but left a44 out of the matrix. It was fixed, not dropped:
      a44 = 1 belongs in the last entry.
variants: {fixed: true}  # a data set: the cube's eight correspondences are the question, and l12-14 reuses them
