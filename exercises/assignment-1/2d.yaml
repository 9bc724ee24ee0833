id: 2d
title: Rotating a point about another point
topic: modeling transformations
points: 2
kind: rotate_about_point
prompt: |
  Given the point ${{point}}$, find its coordinates after rotating it by ${{angle}}°$ about the point
  ${{centre}}$ (a positive angle turns counter-clockwise).

  Write the point as `[x, y]`; exact values such as `2 - sqrt(2)` are welcome.
params:
  point: [1, 1]
  angle: 45
  centre: [2, 2]
answer:
  type: vector
mistakes:
  - name: rotated_about_origin
    params: {centre: [0, 0]}
    credit: 0
    feedback: >-
      You rotated about the origin. To rotate about c, move c to the origin, rotate, and move
      back: T(c) R(θ) T(−c).
  - name: not_moved_back
    formula: ["(point1 - centre1)*cos(angle*pi/180) - (point2 - centre2)*sin(angle*pi/180)",
              "(point1 - centre1)*sin(angle*pi/180) + (point2 - centre2)*cos(angle*pi/180)"]
    credit: 0.5
    feedback: >-
      You moved the centre to the origin and rotated, but did not translate back by T(c). The
      full transform is T(c) R(θ) T(−c).
variants:
  draw:
    point: {each: {range: [-4, 4]}, length: 2}
    angle: {family: readable_angles}
    centre: {each: {range: [-4, 4]}, length: 2}
  constraints:
    - nonzero: "(point1 - centre1)^2 + (point2 - centre2)^2"
    - nonzero: "centre1^2 + centre2^2"
