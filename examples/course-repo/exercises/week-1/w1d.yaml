id: w1d
title: The order of transformations
topic: modeling transformations
points: 1
kind: conceptual
prompt: |
  In the product $T R$ acting on a point $p$ as $T R p$, which transform is applied first?
answer:
  type: choice
  options:
    - id: rotation
      text: The rotation R.
      correct: true
      feedback: Right. The transform next to the point acts first.
    - id: translation
      text: The translation T.
      feedback: A product acts from right to left; T stands leftmost, so it acts last.
