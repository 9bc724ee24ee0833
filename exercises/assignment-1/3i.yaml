id: 3i
title: Weak-perspective and affine cameras
topic: general camera model
points: 2
kind: conceptual
prompt: |
  Explain the meaning of a weak-perspective camera and of an affine camera.

  Answer each part with the id of one option.
answer:
  parts:
    weak_perspective:
      type: choice
      label: A weak-perspective camera
      options:
        - id: common_depth
          text: >-
            The object's depth range is small against its distance Z₀, so all points share the
            depth Z₀: orthographic projection scaled by f/Z₀.
          correct: true
          feedback: >-
            Right. Weak perspective replaces each point's own depth by one reference depth, so
            the projection becomes linear; its error grows with the depth range over the distance.
        - id: orthographic
          text: >-
            Orthographic projection: the depth is simply dropped, so x = X and y = Y, with no
            scaling by distance at all, near or far.
          feedback: >-
            Weak perspective does scale the image, by f/Z₀, so a farther object still looks
            smaller as a whole; only the depth differences within the object are ignored.
        - id: close_objects
          text: >-
            A linear approximation of perspective projection that is accurate when the object is
            close to the camera and its depth range is large.
          feedback: >-
            It is the other way round: weak perspective is accurate when the object is far away
            compared with its own depth range, so that one depth Z₀ serves for all its points.
        - id: short_focal
          text: >-
            A perspective camera with a short focal length, so the perspective effects are weak.
          feedback: >-
            The focal length only scales the image. Weak perspective is an approximation in which
            all points share one depth Z₀, valid when the depth range is small against Z₀.
    affine:
      type: choice
      label: An affine camera
      options:
        - id: linear_map
          text: >-
            Its 3×4 matrix has last row (0, 0, 0, 1): a linear map of the 3D point plus a 2D shift, so parallel 3D lines stay parallel in the image.
          correct: true
          feedback: >-
            Right. With no division by depth the camera is affine; it generalises weak perspective
            (and orthographic and para-perspective projection) and approximates a perspective
            camera for distant scenes.
        - id: pinhole_exact
          text: >-
            The exact matrix model of an ideal pinhole camera, including the division of each
            point by its depth.
          feedback: >-
            An ideal pinhole camera is a perspective camera, which divides by depth. The affine
            camera drops that division and only approximates the pinhole camera.
        - id: same_as_weak
          text: >-
            Just another name for the weak-perspective camera, with exactly the same parameters
            and the same number of degrees of freedom.
          feedback: >-
            Weak perspective is a special case: the affine camera allows any linear 2×3 map plus a
            shift (8 degrees of freedom), including different scales in x and y and skew.
        - id: vanishing_points
          text: >-
            A camera under which parallel 3D lines meet at a vanishing point in the image.
          feedback: >-
            That happens under perspective projection. An affine camera keeps parallel lines
            parallel: it maps points at infinity to points at infinity.
