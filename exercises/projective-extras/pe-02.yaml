id: pe-02
title: The line through two image points
topic: projective geometry
points: 2
kind: formula
prompt: |
  Find the line through the image points $p = {{p}}$ and $q = {{q}}$, in homogeneous
  coordinates $l = (a, b, c)$, so that $a x + b y + c = 0$ for every point $(x, y)$ of it.

  Write it as `[a, b, c]`; any nonzero multiple is the same line.
declare:
  p: vector 2
  q: vector 2
params:
  p: [1, 2]
  q: [4, 3]
where:
  l: cross(hom(p), hom(q))
answer:
  type: homogeneous
  formula: l
mistakes:
  - name: direction_not_line
    formula: vcat(q - p, 0)
    credit: 0
    feedback: >-
      That is the direction from p to q (as a point at infinity), not the line. The line through
      two points is the cross product of their homogeneous coordinates: l = p̃ × q̃.
  - name: points_with_w_zero
    formula: cross(vcat(p, 0), vcat(q, 0))
    credit: 0
    feedback: >-
      You crossed p and q with a last coordinate of 0, which makes them directions; their cross
      product is the line at infinity. Append a 1: l = (x₁, y₁, 1) × (x₂, y₂, 1).
  - name: dropped_the_offset
    formula: "[entry(l, 1), entry(l, 2), 0]"
    credit: 0.5
    feedback: >-
      Your (a, b) is the right normal, but with c = 0 your line passes through the origin. Work c
      out too: it is the third entry of p̃ × q̃ (check it with a x + b y + c = 0 at p).
variants:
  draw:
    p: {each: {range: [-5, 5]}, length: 2}
    q: {each: {range: [-5, 5]}, length: 2}
  constraints:
    - distinct: [p, q]
    - nonzero: "det([p, q])"   # a line through the origin has c = 0, and dropped_the_offset would be right
