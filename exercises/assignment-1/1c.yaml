id: 1c
title: Focal length, distance and the size of the image
topic: geometric image formation
points: 2
kind: conceptual
prompt: |
  Explain what happens to the projection of an object when the focal length gets bigger, and
  what happens to it when the distance to the object gets bigger.

  Answer each part with the id of one option.
answer:
  parts:
    focal_length:
      type: choice
      label: The focal length f gets bigger
      options:
        - id: bigger
          text: The projection gets bigger, in proportion to f.
          correct: true
          feedback: Right. The image coordinates are proportional to f, so doubling f doubles the image.
        - id: smaller
          text: The projection gets smaller, in inverse proportion to f.
          feedback: >-
            The image coordinates are x = fX/Z, y = fY/Z: they are proportional to f, so a longer
            focal length magnifies the image.
        - id: unchanged
          text: The projection keeps its size; only its sharpness changes.
          feedback: In the pinhole model f scales every image coordinate, so the size changes with it.
    distance:
      type: choice
      label: The distance Z to the object gets bigger
      options:
        - id: smaller
          text: The projection gets smaller, in inverse proportion to Z.
          correct: true
          feedback: Right. Size in the image falls off as 1/Z.
        - id: bigger
          text: The projection gets bigger, in proportion to Z.
          feedback: Z divides the image coordinates (x = fX/Z), so a farther object looks smaller.
        - id: unchanged
          text: The projection keeps its size; only its brightness changes.
          feedback: >-
            That holds only for an orthographic projection. Under perspective the image coordinates
            are divided by the depth Z.
