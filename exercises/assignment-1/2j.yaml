id: 2j
title: A perpendicular vector
topic: modeling transformations
points: 1
kind: perpendicular_vector
prompt: |
  Find a vector perpendicular to the vector ${{v}}$.

  Write the vector as `[x, y]`; any nonzero vector perpendicular to it is right.
params:
  v: [1, 3]
answer:
  type: direction
variants:
  draw:
    v: {each: {range: [-6, 6]}, length: 2}
  constraints:
    - nonzero: "v1^2 + v2^2"
