id: l12-05
title: An orthonormal matrix
topic: 3D transformations
points: 3
kind: orthonormality
prompt: |
  Let
  $R = \frac{1}{3}\begin{bmatrix} 2 & -1 & 2 \\ 2 & 2 & -1 \\ -1 & 2 & 2 \end{bmatrix}$.

  - `dots`: the $3 \times 3$ table of dot products of rows, entry $(i, j)$ = row $i$ · row $j$
    (that is, $R R^T$);
  - `orthonormal`: is $R$ orthonormal (dot product 1 when $i = j$, 0 otherwise)? `yes` or `no`;
  - `inverse`: $R^{-1}$;
  - `determinant`: $\det R$.
params:
  R: [["2/3", "-1/3", "2/3"], ["2/3", "2/3", "-1/3"], ["-1/3", "2/3", "2/3"]]
answer:
  parts:
    dots: {type: matrix, label: the row dot products R Rᵀ}
    orthonormal:
      type: choice
      label: is R orthonormal?
      options:
        - {id: "yes", text: "Yes: each row has length 1 and the rows are mutually perpendicular.", feedback: "Each row · itself is (4 + 1 + 4)/9 = 1 and each pair of rows gives 0: R Rᵀ = I."}
        - {id: "no", text: "No.", feedback: "Compute the dot products: (4 + 1 + 4)/9 = 1 on the diagonal, 0 off it."}
    inverse: {type: matrix, label: R⁻¹}
    determinant: {type: number, label: det R}
mistakes:
  - name: inverse_is_R
    part: inverse
    params: {R: [["2/3", "2/3", "-1/3"], ["-1/3", "2/3", "2/3"], ["2/3", "-1/3", "2/3"]]}
    credit: 0
    feedback: >-
      That is R itself. For an orthonormal matrix R Rᵀ = I, so R⁻¹ = Rᵀ: the rows of R become the
      columns of its inverse.
