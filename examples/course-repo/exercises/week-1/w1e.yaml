id: w1e
title: What a pinhole image looks like
topic: geometric image formation
points: 1
kind: conceptual
prompt: |
  How does the image on the back wall of a physical pinhole camera look?
answer:
  type: choice
  options:
    - id: upright
      text: Upright, as the scene.
      feedback: Rays cross at the pinhole, so top and bottom swap.
    - id: mirrored_only
      text: Mirrored left to right, but upright.
      feedback: Both axes flip, not one.
    - id: inverted
      text: Upside down.
      correct: true
      feedback: Right. Rays cross at the pinhole, so both axes flip.
