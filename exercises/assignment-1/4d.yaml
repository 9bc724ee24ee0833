id: 4d
title: Why colours are represented in RGB
topic: color and photometric image formation
points: 1
kind: conceptual
prompt: |
  Explain the reason for using the RGB colour model to represent colours.

  Answer with the id of one option.
answer:
  type: choice
  options:
    - id: three_cones
      text: >-
        The eye has three kinds of cones (sensitive to long, medium and short wavelengths), so three primaries can match most colours we see.
      correct: true
      feedback: >-
        Right. Any spectrum is reduced by the eye to three cone responses, so three numbers
        suffice; cameras and displays use three matching channels.
    - id: three_wavelengths
      text: >-
        Every light is made of exactly three wavelengths, a red, a green and a blue one, which
        are mixed together in varying amounts.
      feedback: >-
        Real spectra are continuous. Three numbers suffice only because the eye reduces any
        spectrum to three cone responses, so different spectra can look the same.
    - id: every_colour
      text: >-
        Red, green and blue light mixed in positive amounts reproduce every colour the eye can
        see.
      feedback: >-
        No three real primaries cover all visible colours: some need a negative amount of one
        primary, as the CIE colour-matching functions show, so RGB has a limited gamut.
    - id: uniform
      text: >-
        Equal distances in RGB correspond to equal differences in the colours that people
        perceive.
      feedback: >-
        RGB is not perceptually uniform; making distances match perceived differences is the
        purpose of LAB. RGB is used because it matches the eye's three cone types.
