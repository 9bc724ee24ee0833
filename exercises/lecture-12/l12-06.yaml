id: l12-06
title: When the transpose is not the inverse
topic: 3D transformations
points: 2
kind: orthonormality
prompt: |
  Let $A = \begin{bmatrix} 1 & 1 & 0 \\ 0 & 1 & 0 \\ 0 & 0 & 1 \end{bmatrix}$ (a shear).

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
        - {id: "yes", text: "Yes.", feedback: "Row 1 · row 1 = 1 + 1 = 2, not 1, and row 1 · row 2 = 1, not 0."}
        - {id: "no", text: "No: its rows are neither of unit length nor perpendicular.", feedback: "Row 1 · row 1 = 2."}
    inverse: {type: matrix, label: A⁻¹}
mistakes:
  - name: transpose_as_inverse
    part: inverse
    answer: [[1, 0, 0], [1, 1, 0], [0, 0, 1]]
    credit: 0
    feedback: >-
      That is Aᵀ. Only an orthonormal matrix (a rotation) has its transpose as its inverse; A Aᵀ
      here has 2 in its corner. Invert A: the shear by +1 is undone by the shear by −1.
