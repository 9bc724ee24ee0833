id: 4g
title: The luminance component Y
topic: color and photometric image formation
points: 2
kind: cie_rgb_to_xyz
prompt: |
  Given the CIE RGB colour model and its conversion to the XYZ model, explain the use of the
  luminance component $Y$.

  The second part is a computation added to the course's question. Answer the first part with the
  id of one option, and the second with a number.
params:
  rgb: [1, 0, 0]
answer:
  parts:
    use:
      type: choice
      label: The use of the luminance component Y
      options:
        - id: luminance
          text: >-
            The perceived brightness, weighted like the eye's sensitivity (most to green); it
            separates brightness from chromaticity.
          correct: true
          feedback: >-
            Right. Y follows the eye's luminous efficiency, which peaks in the green. Y alone is the
            grey-scale image (what black-and-white TV showed), while x and y carry the colour.
        - id: green_channel
          text: >-
            Y is simply the amount of green in the colour: it equals the G value of the CIE RGB
            colour.
          feedback: >-
            Y mixes all three channels, Y = 0.17697 R + 0.81240 G + 0.01063 B. It weighs green most
            because the eye is most sensitive there, but it is a brightness, not a colour channel.
        - id: yellow
          text: >-
            Y is the yellow component, the opposite of blue in an opponent-colour description.
          feedback: >-
            The Y of XYZ has nothing to do with yellow: it is the luminance. Opponent axes such as
            blue-yellow are the a and b of LAB.
        - id: chromaticity
          text: >-
            Y carries the hue and saturation of the colour, while the other two components X and
            Z together carry its brightness.
          feedback: >-
            It is the other way round: Y alone is the brightness, and the chromaticity coordinates
            x = X/(X+Y+Z), y = Y/(X+Y+Z) describe hue and saturation.
        - id: positivity_only
          text: >-
            Y has no meaning of its own: it is there only to make all three colour-matching
            functions positive at every visible wavelength.
          feedback: >-
            Positive matching functions were one aim of XYZ, but Y was chosen on purpose to equal
            the eye's luminous efficiency curve, so it is the luminance.
    Y:
      type: number
      label: the luminance Y of the CIE RGB colour {{rgb}}, using Y = 0.17697 R + 0.81240 G + 0.01063 B
mistakes:
  - name: divided_by_0_17697
    part: Y
    formula: "(0.17697*rgb1 + 0.81240*rgb2 + 0.01063*rgb3)/0.17697"
    credit: 0
    feedback: >-
      You divided by 0.17697 as well. The weights given are already normalised (they sum to 1, so
      white, (1, 1, 1), has Y = 1): the factor 1/0.17697 belongs only to the other form of the
      matrix, whose weights are not. Use Y = 0.17697 R + 0.81240 G + 0.01063 B as it stands.
variants:
  draw:
    rgb: {each: {range: [0, 1], step: "1/10"}, length: 3}
  constraints:
    - positive: "rgb1 + rgb2 + rgb3"
