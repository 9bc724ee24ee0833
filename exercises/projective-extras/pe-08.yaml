id: pe-08
title: The distance from a point to a line
topic: projective geometry
points: 2
kind: formula
prompt: |
  How far is the image point $p = {{p}}$ from the line $l = {{l}}$ (the points with
  $a x + b y + c = 0$ for $l = (a, b, c)$)? Give the distance in pixels.
declare:
  l: vector 3
  p: vector 2
params:
  l: [3, 4, -10]
  p: [4, 2]
where:
  offset: dot(l, hom(p))
  normal: norm([entry(l, 1), entry(l, 2)])
answer:
  type: number
  formula: abs(offset) / normal
mistakes:
  - name: not_normalised
    formula: abs(offset)
    credit: 0.25
    feedback: >-
      |a x + b y + c| is the distance only when (a, b) has length 1. Divide by √(a² + b²) to
      normalise the line first.
  - name: normalised_by_all_three
    formula: abs(offset) / norm(l)
    credit: 0.25
    feedback: >-
      Normalise by the length of the normal (a, b) only, √(a² + b²); c is the line's offset from
      the origin and takes no part in its direction.
detectors:
  sign_flip:
    feedback: A distance is never negative; take the absolute value of a x + b y + c.
variants:
  draw:
    l: {entries: [{range: [-5, 5]}, {range: [-5, 5]}, {range: [-10, 10]}]}
    p: {each: {range: [-5, 5]}, length: 2}
  constraints:
    - nonzero: "entry(l, 1)^2 + entry(l, 2)^2 - 1"   # no line at all, or one already normalised
    - nonzero: "entry(l, 1)^2 + entry(l, 2)^2"
    - nonzero: "offset"                               # a point on the line: every formula gives 0
    - nonzero: "entry(l, 3)"                          # else normalised_by_all_three is right
