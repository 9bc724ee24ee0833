id: 3b
title: World to camera coordinates
topic: general camera model
points: 2
kind: world_to_camera
prompt: |
  The camera is rotated by $R$ and translated by $T$ with respect to the world. Write the
  transformation that converts the world coordinates of a point $P$ to camera coordinates.

  Write an expression in R, T and P, e.g. `R (P + T)`; write a transpose as `R^T` and an
  inverse as `R^-1`.
answer:
  type: transform_product
mistakes:
  - name: rotation_not_inverted
    answer: R (P - T)
    credit: 0.5
    reveals_key: true   # it writes out P' = Rᵀ(P − T)
    feedback: >-
      R rotates the camera's axes into the world's; going from world to camera undoes it, with
      R⁻¹ = Rᵀ. Project P − T onto the camera's axes: P' = Rᵀ(P − T).
  - name: translation_after_rotation
    answer: R^T P - T
    credit: 0.5
    reveals_key: true
    feedback: >-
      T is the camera's position in world coordinates, so subtract it before rotating:
      P' = Rᵀ(P − T), not RᵀP − T.
variants:
  fixed: true   # symbols, no numbers
