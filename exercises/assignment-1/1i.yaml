id: 1i
title: Projecting a 3D point with a projection matrix
topic: geometric image formation
points: 2
kind: matrix_projection
prompt: |
  Given the projection matrix
  $M = {{M}}$ and the 3D
  point $P = {{P}}$, find the coordinates of the 2D point $p$ obtained by projecting $P$
  with $M$.

  Write the point as `[x, y]`.
params:
  M: [[1, 2, 3, 4], [5, 6, 7, 8], [1, 2, 1, 2]]
  P: [1, 2, 3]
answer:
  type: vector
variants:
  draw:
    M: {rows: [{each: {range: [-3, 9]}, length: 4}, {each: {range: [-3, 9]}, length: 4},
               {each: {range: [0, 3]}, length: 4}]}
    P: {each: {range: [-3, 5]}, length: 3}
