id: 2c
title: Rotating a point about the origin
topic: modeling transformations
points: 1
kind: rotate_2d
prompt: |
  Given the point ${{point}}$, find its coordinates after rotating it by ${{angle}}°$ about the
  origin (a positive angle turns counter-clockwise).

  Write the point as `[x, y]`; exact values such as `sqrt(2)` are welcome.
params:
  point: [1, 1]
  angle: 45
answer:
  type: vector
mistakes:
  - name: clockwise
    params: {angle: "-angle"}
    credit: 0.25
    feedback: >-
      You rotated clockwise. A positive angle rotates counter-clockwise:
      x' = x cos θ − y sin θ, y' = x sin θ + y cos θ.
variants:
  draw:
    point: {each: {range: [-4, 4]}, length: 2}
    angle: {family: readable_angles}
  constraints:
    - nonzero: "point1^2 + point2^2"
