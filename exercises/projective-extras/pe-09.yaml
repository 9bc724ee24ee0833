id: pe-09
title: A vanishing point through a full camera
topic: projective geometry
points: 3
kind: formula
prompt: |
  A camera with intrinsic matrix $K = {{K}}$ is turned by ${{theta}}°$ about the world's $y$ axis
  and translated by $t = {{t}}$: its projection matrix is $P = K\,[R \mid t]$ with $R$ the rotation
  by ${{theta}}°$ about $y$. A 3D line passes through $A = {{A}}$ and $B = {{B}}$.

  - `direction`: the direction of the line (any nonzero multiple);
  - `vanishing_point`: the vanishing point of this line and all lines parallel to it, `[x, y]`.
declare:
  K: matrix 3x3
  theta: angle
  t: vector 3
  A: vector 3
  B: vector 3
params:
  K: [[600, 0, 300], [0, 600, 200], [0, 0, 1]]
  theta: 30
  t: [0, 0, 5]
  A: [1, 0, 2]
  B: [2, 1, 4]
where:
  P: K hcat(linear(Ry(theta)), t)
  d: B - A
answer:
  parts:
    direction: {type: direction, label: the line's direction, formula: d}
    vanishing_point: {type: vector, label: the vanishing point in pixels, formula: "dehom(P vcat(d, 0))"}
mistakes:
  - name: projected_B
    part: vanishing_point
    formula: dehom(P hom(B))
    credit: 0
    feedback: >-
      That is the image of B, a point of the line. Lines parallel to AB meet at the image of their
      common direction: the point at infinity (d, 0), so P (d, 0) = K R d, dehomogenised.
  - name: direction_with_w_one
    part: vanishing_point
    formula: dehom(P hom(d))
    credit: 0.25
    feedback: >-
      You gave the direction a last coordinate of 1, which makes it the point d. A direction is a
      point at infinity, (d, 0): the translation t then drops out of P (d, 0).
variants:
  draw:
    theta: {choices: [15, 30, 45, 60]}
    A: {entries: [{range: [-3, 3]}, {range: [-3, 3]}, {range: [1, 4]}]}
    B: {entries: [{range: [-3, 3]}, {range: [-3, 3]}, {range: [5, 8]}]}
  constraints:
    - nonzero: "entry(P vcat(d, 0), 3)"   # a direction parallel to the image plane vanishes at infinity
    - nonzero: "entry(P hom(d), 3)"
    - nonzero: "entry(P hom(B), 3)"
