id: l12-08
title: Euler angles for small rotations
topic: 3D transformations
points: 2
kind: euler_angles
prompt: |
  For small angles, $\cos\phi \approx 1$ and $\sin\phi \approx \phi$ (in radians), and products of
  two angles are dropped, so the Euler rotation $R_z(\gamma) R_y(\beta) R_x(\alpha)$ becomes
  $\begin{bmatrix} 1 & -\gamma & \beta \\ \gamma & 1 & -\alpha \\ -\beta & \alpha & 1 \end{bmatrix}$.
  Write this small-angle matrix for $\alpha = {{alpha}}°$, $\beta = {{beta}}°$, $\gamma = {{gamma}}°$, the angles in
  radians (`pi/180` or decimals with three significant figures).
params:
  alpha: 1
  beta: 2
  gamma: 3
answer:
  parts:
    small_angle: {type: matrix, unit: radians, label: the small-angle rotation}
mistakes:
  - name: angles_left_in_degrees
    part: small_angle
    formula: [[1, "-gamma", "beta"], ["gamma", 1, "-alpha"], ["-beta", "alpha", 1]]
    credit: 0.25
    feedback: >-
      sin φ ≈ φ holds with φ in radians: 1° is π/180 ≈ 0.01745, not 1. Convert each angle before
      putting it in the matrix.
variants:
  draw:
    alpha: {range: [1, 5]}
    beta: {range: [1, 5]}
    gamma: {range: [1, 5]}
  constraints:
    - distinct: [alpha, beta, gamma]   # three different angles, as printed, so a misplaced one shows
