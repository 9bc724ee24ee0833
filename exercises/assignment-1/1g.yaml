id: 1g
title: Why the projection becomes linear in homogeneous coordinates
topic: geometric image formation
points: 1
kind: conceptual
prompt: |
  Explain what makes it possible to write the non-linear projection equation as a linear
  equation in homogeneous coordinates.

  Answer with the id of one option.
answer:
  type: choice
  options:
    - id: up_to_scale
      text: >-
        Points are equal up to scale, so the matrix can output w = Z and leave the division by Z
        to the conversion (x/w, y/w).
      correct: true
      feedback: >-
        Right. Since (x, y, w) and λ(x, y, w) are the same point, the non-linear division by the
        depth moves out of the matrix into the final dehomogenisation: (fX, fY, Z) is (fX/Z, fY/Z).
    - id: plane_w1
      text: >-
        A homogeneous point is its intersection with the plane w = 1, and intersecting with that
        plane is what removes the division.
      feedback: >-
        Intersecting with w = 1 is the division itself (dividing by w), not what removes it. The
        matrix is linear because points are defined only up to scale, so it can output w = Z and
        leave the division by Z to the conversion back to Cartesian coordinates.
    - id: appended_one
      text: >-
        Appending a coordinate equal to 1 to each point lets a translation be written as a
        matrix product.
      feedback: >-
        That is why translations become matrix products, but the non-linear step of the
        projection is the division by Z. It is absorbed because a homogeneous point is defined
        up to scale, so the matrix may output w = Z.
    - id: distant_objects
      text: >-
        For distant objects the depth Z is nearly constant, so dividing by it becomes an
        approximately linear operation.
      feedback: >-
        That is the weak-perspective approximation. The homogeneous equation is exact: it keeps
        the full division by Z by putting Z in the w coordinate.
