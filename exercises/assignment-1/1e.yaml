id: 1e
title: From homogeneous to cartesian coordinates
topic: geometric image formation
points: 1
kind: from_homogeneous
prompt: |
  Given the 2DH point ${{point}}$, find the 2D point corresponding to it.

  Write the point as `[x, y]` or `(x, y)`.
params:
  point: [1, 1, 2]
answer:
  type: vector
mistakes:
  - name: multiplied_by_w
    formula: ["point1*point3", "point2*point3"]
    credit: 0
    feedback: >-
      You multiplied by w. A 2DH point (x, y, w) stands for the 2D point (x/w, y/w): divide by w.
variants:
  draw:
    point: {entries: [{range: [-6, 6]}, {range: [-6, 6]}, {range: [2, 6]}]}
  constraints:
    - nonzero: "point1^2 + point2^2"
