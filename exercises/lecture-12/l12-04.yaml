id: l12-04
title: Rotation about the y axis
topic: 3D transformations
points: 2
kind: rotation_3d
prompt: |
  Rotate about the $y$ axis by $\beta = {{angle}}°$, counter-clockwise looking down the $y$ axis towards
  the origin (so $z$ turns towards $x$). In homogeneous coordinates write

  - `matrix`: the $4 \times 4$ rotation matrix $R_\beta$, with last row $(0, 0, 0, 1)$;
  - `inverse`: its inverse.

  Write each as a list of rows; exact entries such as `sqrt(2)/2` are welcome.
params:
  axis: y
  angle: 45
answer:
  parts:
    matrix: {type: matrix, label: the rotation about y}
    inverse: {type: matrix, label: its inverse, uses: [matrix]}
mistakes:
  - name: sign_pattern_of_x_and_z
    part: matrix
    params: {angle: "-angle"}
    credit: 0.25
    feedback: >-
      You used the sign pattern of the rotations about x and z, which here gives the clockwise
      rotation (the transpose). About y, z turns towards x: the first row is (cos β, 0, sin β, 0)
      and the third (−sin β, 0, cos β, 0).
  - name: inverse_not_transposed
    part: inverse
    params: {angle: "-angle"}
    credit: 0
    feedback: That is the rotation itself. Its inverse is its transpose, the rotation by −β.
variants:
  draw:
    angle: {family: readable_angles}
