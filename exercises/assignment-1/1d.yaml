id: 1d
title: A 2D point in homogeneous coordinates
topic: geometric image formation
points: 2
kind: to_homogeneous
prompt: |
  Given the 2D point ${{point}}$, find its coordinates in homogeneous coordinates (2DH). Find
  another 2DH point that corresponds to the same 2D point.

  Answer with two points, e.g. `{homogeneous: [x, y, w], another: [x, y, w]}`.
params:
  point: [1, 1]
  scale: 2
answer:
  parts:
    homogeneous:
      type: homogeneous
      label: the point in homogeneous coordinates
    another:
      type: homogeneous
      label: another 2DH point for the same 2D point
      distinct_from: homogeneous
variants:
  draw:
    point: {entries: [{range: [-6, 6]}, {range: [-6, 6]}]}
    scale: {range: [2, 5]}
