id: 4h
title: The advantage of the LAB colour space
topic: color and photometric image formation
points: 1
kind: conceptual
prompt: |
  Explain the advantage of the LAB colour space.

  Answer with the ids of every option that applies, as a list.
answer:
  type: choice
  select: all
  options:
    - id: perceptually_uniform
      text: >-
        It is close to perceptually uniform: equal LAB distances are roughly equal perceived
        colour differences.
      correct: true
      feedback: >-
        Right. That makes Euclidean distance in LAB a meaningful measure of colour difference, which
        RGB and XYZ do not offer.
    - id: separate_lightness
      text: >-
        It separates the lightness L from the two colour axes a (green-red) and b (blue-yellow).
      correct: true
      feedback: >-
        Right. Brightness can be changed or compared on its own, without touching the colour, and
        colour without touching brightness.
    - id: fewer_bits
      text: It needs fewer bits per pixel than RGB to store a colour.
      feedback: >-
        LAB also has three components per pixel, so by itself it does not compress anything. Its
        advantages are perceptual uniformity and a separate lightness axis.
    - id: native_hardware
      text: >-
        Cameras and monitors work in LAB directly, so images need no conversion.
      feedback: >-
        Cameras and displays work in RGB. LAB is reached by a non-linear conversion through XYZ and
        a reference white.
    - id: linear_mixing
      text: >-
        It is linear in light intensity, so mixing two lights of different colours amounts to
        adding their LAB values together.
      feedback: >-
        LAB is a non-linear function of XYZ (it uses cube roots), so light mixing is not addition in
        LAB; additive mixing is linear in RGB and XYZ.
