id: pe-04
title: The image of a 3D line
topic: projective geometry
points: 2
kind: formula
prompt: |
  A camera has the projection matrix $P = {{P}}$. A 3D line passes through the points
  $A = {{A}}$ and $B = {{B}}$.

  Find the image of the line, in homogeneous coordinates $l = (a, b, c)$ ($a x + b y + c = 0$).
  Write it as `[a, b, c]`; any nonzero multiple is the same line.
declare:
  P: {type: matrix 3x4, doc: the camera's projection matrix}
  A: vector 3
  B: vector 3
params:
  P: [[2, 0, 1, 2], [0, 2, 1, 0], [0, 0, 1, 1]]
  A: [1, 0, 2]
  B: [0, 1, 4]
where:
  a: P hom(A)
  b: P hom(B)
answer:
  type: homogeneous
  formula: cross(a, b)
mistakes:
  - name: points_as_directions
    formula: cross(P vcat(A, 0), P vcat(B, 0))
    credit: 0
    feedback: >-
      You projected A and B with a last coordinate of 0, as directions, which drops the camera's
      translation (the last column of P). Points take a 1: project (A, 1) and (B, 1), then join
      the two image points with a cross product.
  - name: crossed_before_projecting
    formula: cross(A, B)
    credit: 0
    feedback: >-
      You crossed the 3D points themselves. Project them first, a = P (A, 1) and b = P (B, 1); the
      image line is the line through the two image points, a × b.
variants:
  draw:
    A: {entries: [{range: [-3, 3]}, {range: [-3, 3]}, {range: [1, 5]}]}
    B: {entries: [{range: [-3, 3]}, {range: [-3, 3]}, {range: [1, 5]}]}
  constraints:
    - nonzero: "norm(cross(a, b))"   # two distinct image points, so a line between them
    # each mistake a different line from the right one (lines are equal when their cross product is 0)
    - nonzero: "norm(cross(cross(a, b), cross(A, B)))"
    - nonzero: "norm(cross(cross(a, b), cross(P vcat(A, 0), P vcat(B, 0))))"
