id: 2a
title: Translating a point
topic: modeling transformations
points: 1
kind: translate_2d
prompt: |
  Given the point ${{point}}$, find its coordinates after translating it by ${{t}}$. Perform the
  computation using a transformation matrix.

  Write the point as `[x, y]`.
params:
  point: [1, 1]
  t: [2, 3]
answer:
  type: vector
mistakes:
  - name: subtracted_translation
    formula: ["point1 - t1", "point2 - t2"]
    credit: 0
    feedback: >-
      You moved the point by -t. T(tx, ty) adds the translation: (x + tx, y + ty).
variants:
  draw:
    point: {each: {range: [-6, 6]}, length: 2}
    t: {each: {range: [-6, 6], exclude: [0]}, length: 2}
