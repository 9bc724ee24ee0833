id: l12-14
title: The unit-norm solution of the calibration
topic: camera calibration
points: 2
kind: dlt_calibration
prompt: |
  Take the cube of l12-13 again (the eight corners $X, Y, Z \in \{0, 1\}$ and their images).
  Instead of fixing $a_{44} = 1$, solve $C p = 0$ subject to $\|p\| = 1$: the twelve entries of
  the camera matrix as a unit vector (the singular vector of $C$ for its smallest singular
  value). This fixes the scale up to sign; take the sign that makes $a_{44} > 0$. Give the
  $3 \times 4$ matrix of rows $(a_{11} \dots a_{14})$, $(a_{21} \dots a_{24})$,
  $(a_{41} \dots a_{44})$, exactly (e.g. `sqrt(3)/3`) or to three significant figures.
params:
  world: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0, 0, 1], [1, 0, 1], [0, 1, 1], [1, 1, 1]]
  image: [[1, 1], [3, 1], [1, 3], [3, 3], [1/2, 1/2], [3/2, 1/2], [1/2, 3/2], [3/2, 3/2]]
  normalisation: unit
answer:
  type: matrix
mistakes:
  - name: a44_fixed_instead
    params: {normalisation: a44}
    credit: 0.5
    feedback: >-
      That is the solution with a44 = 1, the same camera at another scale. The question fixes
      the scale by ‖p‖ = 1: divide every entry by the norm of all twelve.
  - name: other_sign
    formula: [["-a11", "-a12", "-a13", "-a14"], ["-a21", "-a22", "-a23", "-a24"], ["-a41", "-a42", "-a43", "-a44"]]
    credit: 0.75
    feedback: >-
      −p is as much a unit-norm solution as p (the singular vector's sign is arbitrary); the
      question asked for the one with a44 > 0.
variants: {fixed: true}  # the data set of l12-13, which this question refers to; drawn here it would no longer be that cube
