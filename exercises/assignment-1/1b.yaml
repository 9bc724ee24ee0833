id: 1b
title: Image plane behind or in front of the centre of projection
topic: geometric image formation
points: 2
kind: conceptual
prompt: |
  Explain the difference between the pinhole camera model where the image plane is behind the
  centre of projection (COP) and the model where it is in front of the COP. Which model
  corresponds better to a physical pinhole camera? How is the other model justified?

  Answer each part with the id of one option.
answer:
  parts:
    difference:
      type: choice
      label: The difference between the two models
      options:
        - id: inverted
          text: >-
            Behind the COP the image is upside down (x = -fX/Z, y = -fY/Z); in front of it the
            image is upright (x = fX/Z, y = fY/Z).
          correct: true
          feedback: >-
            Right. Both planes lie at distance f from the COP, so the similar triangles are the
            same; only the signs of the image coordinates flip, a rotation of the image by 180°.
        - id: size
          text: >-
            The image in front of the COP is larger than the one behind it, because that plane
            is closer to the object.
          feedback: >-
            Both planes are at the same distance f from the COP, so by similar triangles the two
            images have the same size. They differ only in sign: the image behind is inverted.
        - id: linear
          text: >-
            The model with the plane in front gives a linear projection equation, while the
            model with the plane behind gives a non-linear one.
          feedback: >-
            Both models divide by the depth Z, so both are non-linear in Cartesian coordinates
            (and both become linear in homogeneous ones). They differ only in the sign of x and y.
        - id: mirrored
          text: >-
            Behind the COP the image is mirrored left to right only, while up and down are kept
            as in the scene.
          feedback: >-
            A ray through the pinhole flips both coordinates, x = -fX/Z and y = -fY/Z: the image
            is turned by 180° (upside down and left to right), not mirrored in one axis.
    physical:
      type: choice
      label: Which model corresponds better to a physical pinhole camera
      options:
        - id: behind
          text: The model with the image plane behind the COP.
          correct: true
          feedback: >-
            Right. In a real pinhole camera the light passes through the hole and forms an
            inverted image on the film or sensor at the back of the box.
        - id: front
          text: The model with the image plane in front of the COP.
          feedback: >-
            Light cannot form an image on a plane in front of the pinhole, between the hole and
            the scene; in a real camera the film or sensor is behind the hole. The front plane is
            a virtual construction.
        - id: both
          text: Both equally, since they give the same equations up to sign.
          feedback: >-
            They give the same image up to a 180° turn, but only the plane behind the hole
            exists in a physical camera; the plane in front is imagined.
        - id: neither
          text: Neither, because a physical camera has a lens and the pinhole model does not apply.
          feedback: >-
            The question is about a physical pinhole camera, which has no lens; and even a lens
            camera is modelled as a pinhole. In both the image forms behind the COP.
    justification:
      type: choice
      label: How the other model is justified
      options:
        - id: equivalent
          text: >-
            It gives the same image turned upright, by the same similar triangles, and its
            equations have no minus signs.
          correct: true
          feedback: >-
            Right. A virtual image plane at distance f in front of the COP is geometrically
            equivalent to the physical one, and the upright image with x = fX/Z is easier to use.
        - id: negative_values
          text: >-
            The model behind the COP gives negative image coordinates, which cannot be right, so
            the model in front is the correct one.
          feedback: >-
            The negative coordinates are not an error: they say the physical image is inverted.
            The front model is justified because it is equivalent (the same image turned by 180°)
            with simpler signs, not because the other model is wrong.
        - id: lens
          text: >-
            A lens moves the image to the front of the centre of projection, so real cameras
            with lenses follow the front model.
          feedback: >-
            A lens still forms its image behind it, on the sensor. The front plane is a virtual
            plane, justified because it gives the same image up to a 180° turn.
        - id: homogeneous
          text: >-
            Only the model in front of the COP can be written as a matrix equation in
            homogeneous coordinates.
          feedback: >-
            Both can: the matrix of the model behind the COP simply has -f where the other has f.
            The front model is preferred because it is equivalent and its signs are simpler.
