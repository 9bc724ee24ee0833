id: 4f
title: Mapping RGB colours to real-world colours
topic: color and photometric image formation
points: 1
kind: conceptual
prompt: |
  Explain the way by which RGB colours are mapped to real-world colours.

  Answer with the id of one option.
answer:
  type: choice
  options:
    - id: colour_matching
      text: >-
        By colour-matching experiments: observers match each spectral colour with three
        primaries, giving the CIE matching functions.
      correct: true
      feedback: >-
        Right. A colour's RGB values are its spectrum weighted by the matching functions. Some
        wavelengths can only be matched by adding a primary to the test light, a negative amount.
    - id: always_positive
      text: >-
        Every real colour is matched with positive amounts of the three primaries, so the CIE
        RGB values of real colours always lie between 0 and 1.
      feedback: >-
        Some spectral colours, especially blue-greens, cannot be matched: a primary has to be added
        to the test colour, which counts as a negative amount. That is why the CIE defined XYZ.
    - id: single_wavelength
      text: >-
        Each RGB triple stands for one wavelength of light, found between the red, green and blue
        wavelengths.
      feedback: >-
        Most colours, white and purple for instance, are not a single wavelength. RGB values come
        from weighting the whole spectrum by the colour-matching functions.
    - id: sensor_values
      text: >-
        A camera's sensor measures R, G and B directly, so its values are the real-world colour on
        every device.
      feedback: >-
        Sensors and displays respond differently from device to device. A standard mapping, the
        CIE colour-matching functions, ties RGB values to the colours people perceive.
