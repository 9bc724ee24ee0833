id: l12-07
title: Euler angles
topic: 3D transformations
points: 2
kind: euler_angles
prompt: |
  A rotation is broken into three: first about $x$ by $\alpha = {{alpha}}°$, then about $y$ by
  $\beta = {{beta}}°$, then about $z$ by $\gamma = {{gamma}}°$, each counter-clockwise, so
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
    formula: [["cos(b)*cos(g)", "-cos(b)*sin(g)", "sin(b)"],
              ["cos(a)*sin(g) + sin(a)*sin(b)*cos(g)", "cos(a)*cos(g) - sin(a)*sin(b)*sin(g)", "-sin(a)*cos(b)"],
              ["sin(a)*sin(g) - cos(a)*sin(b)*cos(g)", "sin(a)*cos(g) + cos(a)*sin(b)*sin(g)", "cos(a)*cos(b)"]]
    credit: 0.25
    feedback: >-
      That is Rx(α) Ry(β) Rz(γ): the rotations in the opposite order. Rotations do not commute;
      x first means Rx stands rightmost, R = Rz Ry Rx.
variants:
  draw:
    alpha: {choices: [30, 45, 60, 90]}
    beta: {choices: [30, 45, 60, 90]}
    gamma: {choices: [30, 45, 60, 90]}
