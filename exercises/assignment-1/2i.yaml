id: 2i
title: The inverse of a composed transform
topic: modeling transformations
points: 2
kind: inverse_product
prompt: |
  Let $M = R(45°)\,T(1, 2)$ be a transformation in homogeneous coordinates composed of a rotation
  by $45°$ and a translation by $(1, 2)$. Express the inverse of $M$ in terms of a rotation and a
  translation matrix.

  Write a product such as `T(a, b) R(c)`, with angles in degrees.
params:
  product: R(45) T(1, 2)
answer:
  type: transform_product
mistakes:
  - name: order_kept
    answer: R(-45) T(-1, -2)
    credit: 0.5
    feedback: >-
      You inverted each factor but kept their order. The inverse of a product reverses it:
      (AB)⁻¹ = B⁻¹A⁻¹, so (R(45) T(1, 2))⁻¹ = T(−1, −2) R(−45).
