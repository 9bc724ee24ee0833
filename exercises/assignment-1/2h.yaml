id: 2h
title: Undoing a transformation
topic: modeling transformations
points: 2
kind: inverse_matrix
prompt: |
  Let $M = {{M}}$. What transformation matrix reverses its effect?

  Write the 3x3 matrix as a list of rows, e.g. `[[a, b, c], [d, e, f], [g, h, i]]`, with its
  bottom-right entry 1.
params:
  M: [[3, 0, 0], [0, 2, 0], [0, 0, 1]]
answer:
  type: matrix
mistakes:
  - name: negated_scale
    formula: [["-M11", 0, 0], [0, "-M22", 0], [0, 0, 1]]
    credit: 0
    feedback: >-
      Negating the scale factors mirrors the point instead of undoing the scaling. The inverse
      of S(sx, sy) is S(1/sx, 1/sy).
variants:
  draw:
    M: {rows: [[{range: [2, 6]}, 0, 0], [0, {range: [2, 6]}, 0], [0, 0, 1]]}
