id: 2i
title: The inverse of a composed transform
topic: modeling transformations
points: 2
kind: inverse_product
prompt: |
  Let $M = {{product}}$ be a transformation in homogeneous coordinates composed of a rotation
  and a translation. Express the inverse of $M$ in terms of a rotation and a translation matrix.

  Write a product such as `T(a, b) R(c)`, with angles in degrees.
params:
  product: R(45) T(1, 2)
answer:
  type: transform_product
  form: [elementary_factors]  # "in terms of a rotation and a translation matrix": not (R T)^-1
  form_credit: 0  # (R T)^-1 restates the question: no step of the inverse is done (docs/credit.md)
variants:
  draw:
    product: {format: "R({a}) T({x}, {y})", with: {a: {family: readable_angles}, x: {range: [-5, 5], exclude: [0]},
                                                   y: {range: [-5, 5], exclude: [0]}}}
detectors:
  reversed_order:
    credit: 0.5
    reveals_key: true   # it writes out T(−t) R(−θ)
    feedback: >-
      You inverted each factor but kept their order. The inverse of a product reverses it:
      (AB)⁻¹ = B⁻¹A⁻¹, so the inverse of R(θ) T(t) is T(−t) R(−θ).
