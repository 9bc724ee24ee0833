id: 4e
title: The diagonal of the RGB cube
topic: color and photometric image formation
points: 1
kind: conceptual
prompt: |
  Given the RGB colour cube, what are the colours along the line that connects $(0, 0, 0)$ with
  $(1, 1, 1)$?

  Answer with the id of one option.
answer:
  type: choice
  options:
    - id: greys
      text: Shades of grey, from black at (0, 0, 0) to white at (1, 1, 1).
      correct: true
      feedback: >-
        Right. On the diagonal R = G = B, so there is no hue, only intensity: the grey axis of the
        cube.
    - id: all_hues
      text: >-
        All the hues of the rainbow, in order from red through green to blue.
      feedback: >-
        On the diagonal R = G = B, so no channel dominates and there is no hue. The hues lie
        around the diagonal, away from it.
    - id: secondaries
      text: The secondary colours, cyan, magenta and yellow, in between.
      feedback: >-
        Cyan, magenta and yellow are corners of the cube, (0, 1, 1), (1, 0, 1) and (1, 1, 0). The
        diagonal from black to white holds the greys.
    - id: reds
      text: >-
        Dark red at first, getting lighter and lighter along the line until it turns into white.
      feedback: >-
        The shades of red lie on the edge from (0, 0, 0) to (1, 0, 0). On the main diagonal the
        three channels are equal, which gives grey.
