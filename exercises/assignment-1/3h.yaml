id: 3h
title: Radial lens distortion
topic: general camera model
points: 2
kind: conceptual
prompt: |
  Explain what happens to the camera model when radial lens distortion is taken into account.
  What complication does radial distortion introduce?

  Answer each part with the id of one option.
answer:
  parts:
    model:
      type: choice
      label: What happens to the camera model
      options:
        - id: radial_scaling
          text: >-
            Each image point is moved along the radius by a factor λ = 1 + κ₁d² + κ₂d⁴ + … of
            its distance d from the centre.
          correct: true
          feedback: >-
            Right. The distortion coefficients κ join the camera's parameters, and because λ
            differs from point to point the model is no longer a single matrix.
        - id: constant_matrix
          text: >-
            One more constant 3×3 matrix is multiplied in front of K*, and the whole model stays
            a single linear matrix product.
          feedback: >-
            The distortion is often written as a diagonal matrix in front of K*, but its factor λ
            depends on each point's distance from the centre, so the model is no longer linear.
        - id: focal_length
          text: >-
            Only the focal length changes, since a distorting lens has a different effective
            focal length.
          feedback: >-
            Changing f scales every point by the same factor. Radial distortion scales points by
            an amount that grows with their distance from the centre, so straight lines bend.
        - id: skew
          text: >-
            The image axes become skewed, so the skew parameter of K* takes up the distortion.
          feedback: >-
            Skew is a linear shear of the image axes. Radial distortion moves points towards or
            away from the centre, by an amount that depends on their distance from it.
    complication:
      type: choice
      label: The complication it introduces
      options:
        - id: non_linear
          text: >-
            The projection is no longer linear in the parameters, so calibration needs a non-linear estimation rather than a linear least-squares fit.
          correct: true
          feedback: >-
            Right. The linear method that estimates M from 3D-2D point pairs no longer fits the
            model; the distortion coefficients and the other parameters are found by non-linear
            optimisation, often starting from the linear estimate.
        - id: no_reconstruction
          text: >-
            It makes accurate photo-realistic reconstructions impossible.
          feedback: >-
            Once the distortion coefficients are estimated, the image can be undistorted and used
            as well as any other. The real complication is that the projection becomes
            non-linear, so calibration needs non-linear estimation.
        - id: depth_lost
          text: >-
            The depth of the scene points can no longer be recovered from several images of the
            scene, even after calibration.
          feedback: >-
            Distortion only moves image points radially; once it is modelled, depth can be
            recovered as without it. The complication is that the model becomes non-linear.
        - id: centre_unknown
          text: >-
            The distortion is strongest at the centre of the image, so the optical centre (u0,
            v0) can no longer be located in the image.
          feedback: >-
            Radial distortion is zero at the centre and grows towards the edges. The complication
            is the non-linearity it adds to the model.
