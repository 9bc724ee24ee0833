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
mistakes:
  - name: divided_by_Z
    formula: ["(M11*P1 + M12*P2 + M13*P3 + M14)/P3", "(M21*P1 + M22*P2 + M23*P3 + M24)/P3"]
    credit: 0
    feedback: >-
      You divided by the point's Z. M P̃ = (x, y, w) is the image point in homogeneous
      coordinates: divide x and y by its own last entry w, not by a coordinate of P.
variants:
  draw:
    M: {rows: [{each: {range: [-3, 9]}, length: 4}, {each: {range: [-3, 9]}, length: 4},
               {each: {range: [0, 3]}, length: 4}]}
    P: {each: {range: [-3, 5]}, length: 3}
  constraints:
    - nonzero: "P3"   # divided_by_Z needs a Z to divide by
