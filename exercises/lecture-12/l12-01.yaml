id: l12-01
title: The 3D translation matrix and its inverse
topic: 3D transformations
points: 2
kind: translation_3d
prompt: |
  A point $(x_1, y_1, z_1)$ is translated by $(d_x, d_y, d_z) = {{t}}$ to
  $(x_2, y_2, z_2)$. In homogeneous coordinates (column vectors $(x, y, z, 1)$) write

  - `matrix`: the $4 \times 4$ translation matrix $T$ with $(x_2, y_2, z_2, 1)^T = T\,(x_1, y_1, z_1, 1)^T$;
  - `inverse`: the matrix $T^{-1}$ that takes the point back, so that $T^{-1} T = I$.

  Write each as a list of rows, e.g. `[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]`.
params:
  t: [2, -3, 5]
answer:
  parts:
    matrix: {type: matrix, label: the translation matrix T}
    inverse: {type: matrix, label: its inverse T⁻¹, uses: [matrix]}
mistakes:
  - name: inverse_not_negated
    part: inverse
    formula: [[1, 0, 0, t1], [0, 1, 0, t2], [0, 0, 1, t3], [0, 0, 0, 1]]
    credit: 0
    feedback: >-
      That is T itself. The inverse moves the point back: it translates by −dx, −dy, −dz, and
      T⁻¹ T = I.
  - name: transpose_as_inverse
    part: inverse
    formula: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [t1, t2, t3, 1]]
    credit: 0
    feedback: >-
      That is the transpose of T. Only a rotation has its transpose as inverse (it is
      orthonormal); a translation is not: its inverse translates back, by −dx, −dy, −dz, in the
      last column.
variants:
  draw:
    t: {each: {range: [-6, 6], exclude: [0]}, length: 3}
