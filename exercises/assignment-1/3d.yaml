id: 3d
title: The meaning of R* and T*
topic: general camera model
points: 2
kind: conceptual
prompt: |
  Given the transformation between world and camera coordinates
  $M = \begin{bmatrix} R^* & T^* \\ 0 & 1 \end{bmatrix}$, explain the meaning of $R^*$ and $T^*$.
  (As in 3b, $R$ and $T$ are the camera's rotation and translation with respect to the world.)

  Answer each part with the id of one option.
answer:
  parts:
    R_star:
      type: choice
      label: R*
      options:
        - id: inverse_rotation
          text: >-
            R* = Rᵀ, the inverse of the camera's rotation: the rotation of the world with
            respect to the camera.
          correct: true
          feedback: >-
            Right. M takes world coordinates to camera coordinates, so it undoes the camera's
            rotation, and for a rotation the inverse is the transpose.
        - id: camera_rotation
          text: >-
            R* = R, the rotation of the camera with respect to the world, the same matrix as in
            3b and 3c.
          feedback: >-
            M maps world coordinates to camera coordinates, so it must undo the camera's
            rotation: R* = R⁻¹ = Rᵀ, the rotation of the world with respect to the camera.
        - id: intrinsic
          text: >-
            R* holds internal parameters of the camera, such as the focal length and the pixel
            scales.
          feedback: >-
            Those intrinsic parameters are in K*. R* is a pure rotation (orthonormal, determinant
            1), part of the camera's extrinsic pose.
        - id: any_matrix
          text: >-
            R* is any invertible 3×3 matrix that takes world coordinates to camera coordinates,
            scaling and shear included.
          feedback: >-
            Changing from the world frame to the camera frame keeps lengths and angles, so R* is
            orthonormal, a rotation. Scaling to pixels happens later, in K*.
    T_star:
      type: choice
      label: T*
      options:
        - id: world_origin
          text: T* = -RᵀT, the position of the world origin in camera coordinates.
          correct: true
          feedback: >-
            Right. P' = Rᵀ(P - T) = RᵀP - RᵀT, so the translation applied after the rotation is
            -RᵀT: the world origin (P = 0) seen from the camera.
        - id: camera_position
          text: T* = T, the position of the camera centre in world coordinates.
          feedback: >-
            T is the camera centre in world coordinates, but M applies its translation after the
            rotation, P' = R*P + T*. From P' = Rᵀ(P - T) that gives T* = -RᵀT.
        - id: minus_T
          text: T* = -T, the camera's translation undone.
          feedback: >-
            -T would be right if the translation were applied before the rotation. In M it comes
            after: P' = Rᵀ(P - T) = RᵀP - RᵀT, so T* = -RᵀT.
        - id: principal_point
          text: T* moves the image origin to the optical centre (u0, v0) in pixels.
          feedback: >-
            That 2D shift is part of K*, the intrinsic parameters. T* is a 3D translation between
            the world and camera frames, an extrinsic parameter.
