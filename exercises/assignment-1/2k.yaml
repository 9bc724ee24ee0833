id: 2k
title: Projecting a vector onto a direction
topic: modeling transformations
points: 2
kind: vector_projection
prompt: |
  Find the projection of the vector ${{u}}$ onto the direction defined by the vector ${{v}}$.

  Write the vector as `[x, y]`, exactly (`34/29`) or to three significant figures.
params:
  u: [1, 3]
  v: [2, 5]
answer:
  type: vector
mistakes:
  - name: divided_by_length_once
    formula: ["(u1*v1 + u2*v2)/sqrt(v1^2 + v2^2)*v1", "(u1*v1 + u2*v2)/sqrt(v1^2 + v2^2)*v2"]
    credit: 0.25
    feedback: >-
      You divided u·v by |v| once, not by |v|² = v·v. The projection is (u·v / v·v) v; dividing
      by |v| once gives the scalar length of the projection, which must then multiply the unit
      vector v/|v|.
variants:
  draw:
    u: {each: {range: [-5, 5]}, length: 2}
    v: {each: {range: [-5, 5]}, length: 2}
  constraints:
    - nonzero: "u1*v1 + u2*v2"
    - positive: "v1^2 + v2^2 - 1"   # a unit v makes dividing by |v| once give the right answer
