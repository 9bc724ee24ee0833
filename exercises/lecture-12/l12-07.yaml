id: l12-07
title: Euler angles
topic: 3D transformations
points: 2
kind: euler_angles
prompt: |
  A rotation is broken into three: first about $x$ by $\alpha = 90°$, then about $y$ by
  $\beta = 45°$, then about $z$ by $\gamma = 90°$, each counter-clockwise, so
  $R = R_z(\gamma)\,R_y(\beta)\,R_x(\alpha)$ (the rotation applied first stands rightmost).
  Write the $3 \times 3$ matrix $R$ as a list of rows; exact entries such as `sqrt(2)/2` are welcome.
params:
  alpha: 90
  beta: 45
  gamma: 90
answer:
  parts:
    rotation: {type: matrix, label: R = Rz(γ) Ry(β) Rx(α)}
mistakes:
  - name: reversed_order
    part: rotation
    answer: "[[0, -sqrt(2)/2, sqrt(2)/2], [0, -sqrt(2)/2, -sqrt(2)/2], [1, 0, 0]]"
    credit: 0.25
    feedback: >-
      That is Rx(α) Ry(β) Rz(γ): the rotations in the opposite order. Rotations do not commute;
      x first means Rx stands rightmost, R = Rz Ry Rx.
