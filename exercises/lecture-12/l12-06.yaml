id: l12-06
title: When the transpose is not the inverse
topic: 3D transformations
points: 2
kind: orthonormality
prompt: |
  Let $A = {{R}}$ (a shear).

  - `orthonormal`: is $A$ orthonormal? `yes` or `no`;
  - `inverse`: $A^{-1}$.
params:
  R: [[1, 1, 0], [0, 1, 0], [0, 0, 1]]
answer:
  parts:
    orthonormal:
      type: choice
      label: is A orthonormal?
      options:
        - {id: "yes", text: "Yes.", feedback: "Row 1 · row 1 = 1 + k², not 1, and row 1 · row 2 = k, not 0 (k the entry above the diagonal)."}
        - {id: "no", text: "No: row 1 is neither of unit length nor perpendicular to row 2.", feedback: "Row 1 · row 1 = 1 + k² (k the entry above the diagonal), not 1."}
    inverse: {type: matrix, label: A⁻¹}
mistakes:
  - name: transpose_as_inverse
    part: inverse
    formula: [[R11, R21, R31], [R12, R22, R32], [R13, R23, R33]]
    credit: 0
    feedback: >-
      That is Aᵀ. Only an orthonormal matrix (a rotation) has its transpose as its inverse; A Aᵀ
      here has 1 + k² in its corner. Invert A: the shear by k is undone by the shear by −k.
variants:
  draw:
    R: {rows: [[1, {range: [-3, 3], exclude: [0]}, 0], [0, 1, 0], [0, 0, 1]]}   # a shear by k ≠ 0
