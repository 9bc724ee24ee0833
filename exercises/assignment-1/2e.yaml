id: 2e
title: The order of a composed transform
topic: modeling transformations
points: 1
kind: composition_order
prompt: |
  I want first to rotate an object using a matrix $R$ and then translate it using a matrix $T$.
  What is the combined matrix, expressed in terms of $R$ and $T$, to apply to the object?

  Write a product of R and T, e.g. `A B`.
params:
  steps: [R, T]
answer:
  type: transform_product
variants:
  fixed: true   # the order of R and T is the question
