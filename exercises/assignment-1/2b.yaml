id: 2b
title: Scaling a point
topic: modeling transformations
points: 1
kind: scale_2d
prompt: |
  Given the point ${{point}}$, find its coordinates after scaling it by ${{s}}$, using a
  transformation matrix.

  Write the point as `[x, y]`.
params:
  point: [1, 1]
  s: [2, 2]
answer:
  type: vector
mistakes:
  - name: added_scale
    formula: ["point1 + s1", "point2 + s2"]
    credit: 0
    feedback: >-
      You added the scale factors. Scaling multiplies each coordinate: S(sx, sy) maps (x, y) to
      (sx·x, sy·y).
variants:
  draw:
    point: {each: {range: [-6, 6], exclude: [0]}, length: 2}
    s: {each: {range: [2, 5]}, length: 2}
  constraints:
    - nonzero: "(point1*s1 - point1 - s1)^2 + (point2*s2 - point2 - s2)^2"   # keeps added_scale visible
