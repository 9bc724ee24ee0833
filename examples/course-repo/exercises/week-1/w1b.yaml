id: w1b
title: Translating a point
topic: modeling transformations
points: 1
kind: translate_2d
prompt: |
  Translate the point ${{point}}$ by ${{t}}$.

  Write the point as `[x, y]`.
params:
  point: [1, 2]
  t: [3, -1]
answer:
  type: vector
mistakes:
  - name: subtracted_translation
    formula: ["point1 - t1", "point2 - t2"]
    credit: 0
    feedback: You moved the point by -t; a translation adds t.
variants:
  draw:
    point: {each: {range: [-6, 6]}, length: 2}
    t: {each: {range: [-6, 6], exclude: [0]}, length: 2}
