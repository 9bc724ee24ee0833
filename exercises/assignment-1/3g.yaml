id: 3g
title: The skew parameter
topic: general camera model
points: 1
kind: conceptual
prompt: |
  Explain the reason for including a 2D skew parameter in the camera model.

  Answer with the id of one option.
answer:
  type: choice
  options:
    - id: axes_not_perpendicular
      text: >-
        The rows and columns of the sensor array may not be exactly perpendicular; skew models
        the angle between them.
      correct: true
      feedback: >-
        Right. A manufacturing error can leave the rows and columns of pixels at an angle θ ≠ 90°;
        the skew entry of K* models that shear. For most modern cameras it is close to zero.
    - id: rectangular_pixels
      text: >-
        The pixels may be rectangular rather than square, with a different size in the x
        direction than in the y direction.
      feedback: >-
        Different pixel sizes are modelled by the two scale factors k_u ≠ k_v. Skew is the angle
        between the image axes, a shear, which is a different effect.
    - id: rotated_camera
      text: >-
        The camera may be turned about its optical axis with respect to the world, which tilts the
        image.
      feedback: >-
        A turn of the camera is part of its rotation R*, an extrinsic parameter. Skew is an
        internal property of the sensor: its axes are not perpendicular.
    - id: curved_lines
      text: >-
        The lens may bend straight lines near the edges of the image, and skew corrects for this
        bending.
      feedback: >-
        That is radial distortion, which is non-linear and cannot be put in K*. Skew is a linear
        shear of the image axes.
