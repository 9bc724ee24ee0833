id: l12-05
title: An orthonormal matrix
topic: 3D transformations
points: 3
kind: orthonormality
prompt: |
  Let
  $R = {{R}}$.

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
        - {id: "yes", text: "Yes: each row has length 1 and the rows are mutually perpendicular.", feedback: "Each row · itself is 1 (the squares of its entries sum to 1) and each pair of rows gives 0: R Rᵀ = I."}
        - {id: "no", text: "No.", feedback: "Compute the dot products of your R's rows: 1 on the diagonal (the squares of a row's entries sum to 1), 0 off it."}
    inverse: {type: matrix, label: R⁻¹}
    determinant: {type: number, label: det R}
mistakes:
  - name: inverse_is_R
    part: inverse
    formula: [[R11, R12, R13], [R21, R22, R23], [R31, R32, R33]]
    credit: 0
    feedback: >-
      That is R itself. For an orthonormal matrix R Rᵀ = I, so R⁻¹ = Rᵀ: the rows of R become the
      columns of its inverse.
variants:
  draw:
    # exact rotations with entries in thirds; none symmetric, or R⁻¹ = Rᵀ would equal R (inverse_is_R)
    R: {choices: [[["2/3", "-1/3", "2/3"], ["2/3", "2/3", "-1/3"], ["-1/3", "2/3", "2/3"]],
                  [["2/3", "2/3", "-1/3"], ["-1/3", "2/3", "2/3"], ["2/3", "-1/3", "2/3"]],
                  [["2/3", "-2/3", "-1/3"], ["2/3", "1/3", "2/3"], ["-1/3", "-2/3", "2/3"]],
                  [["1/3", "2/3", "2/3"], ["-2/3", "2/3", "-1/3"], ["-2/3", "-1/3", "2/3"]]]}
