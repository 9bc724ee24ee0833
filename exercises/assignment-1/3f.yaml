id: 3f
title: Intrinsic and extrinsic parameters in K*[R*|T*]
topic: general camera model
points: 2
kind: intrinsic_extrinsic_split
prompt: |
  The projection matrix of a general camera is $M = K^*[R^* | T^*]$. Explain which parts contain
  the intrinsic and which the extrinsic parameters of the camera.

  Answer each part with the ids of every option that applies, as a list.
answer:
  parts:
    intrinsic:
      type: choice
      label: The parts that contain the intrinsic parameters
      select: all
      options:
        - id: K
          text: K*, the 3×3 upper-triangular matrix on the left
          feedback: >-
            K* is the camera's internal calibration: the focal length in pixels (f k_u, f k_v),
            the optical centre (u0, v0) and the skew. These are intrinsic: they stay the same
            wherever the camera is put.
        - id: R
          text: R*, the 3×3 rotation
          feedback: >-
            R* is the camera's orientation relative to the world. It changes when you turn the
            camera, not when you change its lens or sensor, so it is extrinsic.
        - id: T
          text: T*, the 3×1 translation
          feedback: >-
            T* says where the world origin is relative to the camera. It changes when you move
            the camera, so it is extrinsic.
    extrinsic:
      type: choice
      label: The parts that contain the extrinsic parameters
      select: all
      options:
        - id: K
          text: K*, the 3×3 upper-triangular matrix on the left
          feedback: >-
            K* holds the focal length, pixel scales, optical centre and skew: properties of the
            camera itself, the same wherever it stands, so they are intrinsic.
        - id: R
          text: R*, the 3×3 rotation
          feedback: >-
            R* is the camera's orientation with respect to the world, part of its pose, so it is
            extrinsic.
        - id: T
          text: T*, the 3×1 translation
          feedback: >-
            T* is the translation between the world and camera frames, part of the camera's
            pose, so it is extrinsic.
