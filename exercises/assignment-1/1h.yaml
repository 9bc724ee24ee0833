id: 1h
title: The dimensions of M = K[I|0]
topic: geometric image formation
points: 2
kind: projection_dimensions
prompt: |
  Given the projection matrix $M = K[I|0]$, write the dimensions of $M$ and of the submatrices
  $K$, $I$ and $0$.

  Write each as rows x columns (`2x5` is 2 rows and 5 columns), by name:
  `{M: ..., K: ..., I: ..., "0": ...}`.
params:
  space: 3
answer:
  parts:
    M: {type: dimensions, label: "M"}
    K: {type: dimensions, label: "K"}
    I: {type: dimensions, label: "I"}
    "0": {type: dimensions, label: "0"}
mistakes:
  - name: M_square
    part: M
    answer: 3x3
    credit: 0
    feedback: >-
      M maps a 3D point in homogeneous coordinates (4 entries) to an image point in homogeneous
      coordinates (3 entries), so it is 3x4: K (3x3) times [I|0] (3x4).
variants:
  fixed: true   # the shapes of K[I|0] are the question
