id: l12-03
title: Rotation about the z axis, and its inverse as a transpose
topic: 3D transformations
points: 2
kind: rotation_3d
prompt: |
  A point is rotated about the $z$ axis by $\theta = {{angle}}°$, counter-clockwise (looking down the
  $z$ axis towards the origin, $x$ turns towards $y$). In homogeneous coordinates write

  - `matrix`: the $4 \times 4$ rotation matrix $R_\theta$, with last row $(0, 0, 0, 1)$;
  - `inverse`: $R_\theta^{-1}$. (The lecture's shortcut: a rotation is orthonormal, so its
    inverse is its transpose.)

  Write each as a list of rows; exact entries such as `sqrt(3)/2` or decimals with three
  significant figures.
params:
  axis: z
  angle: 30
answer:
  parts:
    matrix: {type: matrix, label: the rotation R_θ about z}
    inverse: {type: matrix, label: its inverse, uses: [matrix]}
mistakes:
  - name: clockwise_rotation
    part: matrix
    params: {angle: "-angle"}
    credit: 0.25
    feedback: >-
      This is the transpose: a rotation by −θ (clockwise). Counter-clockwise about z the first
      row is (cos θ, −sin θ, 0, 0) and the second (sin θ, cos θ, 0, 0).
  - name: inverse_not_transposed
    part: inverse
    params: {angle: "-angle"}
    credit: 0
    feedback: >-
      That is R_θ itself. Its inverse turns back by −θ, which is the transpose: the rows of R_θ
      become its columns, and R_θᵀ R_θ = I because cos²θ + sin²θ = 1.
variants:
  draw:
    angle: {family: readable_angles}
