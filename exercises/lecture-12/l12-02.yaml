id: l12-02
title: The 3D scaling matrix and its inverse
topic: 3D transformations
points: 2
kind: scaling_3d
prompt: |
  A point $(x_1, y_1, z_1)$ is scaled about the origin by $(S_x, S_y, S_z) = {{s}}$ to
  $(x_2, y_2, z_2)$. In homogeneous coordinates write

  - `matrix`: the $4 \times 4$ scaling matrix $S$, with $(x_2, y_2, z_2, 1)^T = S\,(x_1, y_1, z_1, 1)^T$;
  - `inverse`: its inverse $S^{-1}$, which undoes the scaling ($S^{-1} S = I$).

  Write each as a list of rows; fractions such as `1/4` are welcome.
params:
  s: [2, 4, 1/2]
answer:
  parts:
    matrix: {type: matrix, label: the scaling matrix S}
    inverse: {type: matrix, label: its inverse S⁻¹, uses: [matrix]}
mistakes:
  - name: inverse_negated
    part: inverse
    formula: [["-s1", 0, 0, 0], [0, "-s2", 0, 0], [0, 0, "-s3", 0], [0, 0, 0, 1]]
    credit: 0
    feedback: >-
      Negating the scale factors mirrors the point; it does not undo the scaling. The inverse of
      S(Sx, Sy, Sz) is S(1/Sx, 1/Sy, 1/Sz).
  - name: inverse_is_itself
    part: inverse
    formula: [[s1, 0, 0, 0], [0, s2, 0, 0], [0, 0, s3, 0], [0, 0, 0, 1]]
    credit: 0
    feedback: That is S itself. Its inverse divides by each factor instead of multiplying.
variants:
  draw:
    # no factor of 1 or -1: then S is its own inverse and inverse_is_itself would be right
    s: {each: {choices: [2, 3, 4, 5, "1/2", "1/3", "1/4", "1/5"]}, length: 3}
