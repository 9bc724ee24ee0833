id: 3a
title: Why a general projection matrix is needed
topic: general camera model
points: 1
kind: conceptual
prompt: |
  Explain the need for a general projection matrix that uses different coordinate systems for
  camera and image.

  Answer with the ids of every option that applies, as a list.
answer:
  type: choice
  select: all
  options:
    - id: world_frame
      text: >-
        Scene points are given in a world frame, in which the camera has its own position and
        orientation: a translation and a rotation.
      correct: true
      feedback: >-
        Right. The simple model K[I|0] assumes the camera frame is the world frame; a general
        camera needs its pose [R*|T*] to bring world points into camera coordinates first.
    - id: pixel_units
      text: >-
        Images are measured in pixels from a corner, not in millimetres from the optical centre,
        with possibly different x and y scales.
      correct: true
      feedback: >-
        Right. Camera coordinates are metric with the origin on the optical axis; image
        coordinates need the scales k_u, k_v and the offset (u0, v0), held in K*.
    - id: remove_division
      text: >-
        The simple pinhole projection is non-linear in the depth, and only the general matrix
        removes the division by Z from the projection.
      feedback: >-
        Homogeneous coordinates already make the simple model K[I|0] linear. The general matrix
        is needed because world, camera and image use different frames and units.
    - id: lens_distortion
      text: >-
        The pinhole model ignores lens distortion, and the general projection matrix is there
        to correct for it.
      feedback: >-
        A projection matrix is linear in homogeneous coordinates and cannot represent radial
        distortion, which is modelled by a separate non-linear step.
    - id: back_and_forth
      text: >-
        It lets you move back and forth between 3D world coordinates and 2D image coordinates.
      feedback: >-
        Projection only goes from 3D to 2D: a 3×4 matrix has no inverse, and an image point fixes
        only a ray, not a 3D point. The general matrix is needed because the frames differ.
