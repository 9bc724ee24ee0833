id: 2j
title: A perpendicular vector
topic: modeling transformations
points: 1
kind: perpendicular_vector
prompt: |
  Find a vector perpendicular to the vector $(1, 3)$.

  Write the vector as `[x, y]`; any nonzero vector perpendicular to it is right.
params:
  v: [1, 3]
answer:
  type: direction
