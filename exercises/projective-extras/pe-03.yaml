id: pe-03
title: Where two lines meet
topic: projective geometry
points: 2
kind: formula
prompt: |
  Two image lines are given in homogeneous coordinates, $l = {{l}}$ and $m = {{m}}$ (a line
  $(a, b, c)$ is the set of points with $a x + b y + c = 0$).

  - `homogeneous`: their intersection in homogeneous coordinates;
  - `point`: the same point in cartesian coordinates, `[x, y]`.
declare:
  l: vector 3
  m: vector 3
params:
  l: [1, -1, 1]
  m: [2, 1, -8]
where:
  x: cross(l, m)
answer:
  parts:
    homogeneous: {type: homogeneous, label: the intersection in homogeneous coordinates, formula: x}
    point: {type: vector, label: the intersection as a cartesian point, formula: dehom(x)}
mistakes:
  - name: middle_sign
    part: homogeneous
    formula: "[entry(x, 1), -entry(x, 2), entry(x, 3)]"
    credit: 0
    feedback: >-
      The middle entry of your cross product has the wrong sign. Expanded along the first row,
      l × m = (l₂m₃ − l₃m₂, l₃m₁ − l₁m₃, l₁m₂ − l₂m₁): the middle cofactor carries a minus.
  - name: divided_by_the_first
    part: point
    formula: "[entry(x, 2)/entry(x, 1), entry(x, 3)/entry(x, 1)]"
    credit: 0
    feedback: >-
      You divided by the first coordinate. A homogeneous point (x, y, w) is the cartesian point
      (x/w, y/w): divide by the last one.
  - name: moved_c_without_its_sign
    part: point
    formula: "solve([[entry(l, 1), entry(l, 2)], [entry(m, 1), entry(m, 2)]], [entry(l, 3), entry(m, 3)])"
    credit: 0.25
    feedback: >-
      You solved a x + b y = c instead of a x + b y = −c: moving c to the right-hand side changes
      its sign. The cross product l × m avoids the bookkeeping.
variants:
  draw:
    l: {each: {range: [-4, 4]}, length: 3}
    m: {each: {range: [-4, 4]}, length: 3}
  constraints:
    - nonzero: "entry(x, 3)"   # parallel lines meet at infinity: no cartesian point
    - nonzero: "entry(x, 1)"   # divided_by_the_first must divide by something
    - nonzero: "entry(x, 2)"   # else middle_sign is the right answer
    - nonzero: "norm(dehom(x) - [entry(x, 2)/entry(x, 1), entry(x, 3)/entry(x, 1)])"
