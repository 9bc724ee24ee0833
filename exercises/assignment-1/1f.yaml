id: 1f
title: The homogeneous point (1, 1, 0)
topic: geometric image formation
points: 2
kind: point_at_infinity
prompt: |
  Explain the meaning of the 2DH point $(1, 1, 0)$.

  Answer the first part with the id of one option, and the second with the direction as `[x, y]`.
params:
  point: [1, 1, 0]
answer:
  parts:
    meaning:
      type: choice
      label: What the point (1, 1, 0) is
      options:
        - id: point_at_infinity
          text: >-
            A point at infinity (an ideal point): the point where all lines with the direction
            (1, 1) meet.
          feedback: >-
            With w = 0 there is no Cartesian point (x/w, y/w): (1, 1, 0) is the limit of
            (t, t, 1), that is (1, 1, 1/t), as t grows, the common point of every line of
            direction (1, 1).
        - id: finite_point
          text: The 2D point (1, 1), since the last coordinate can simply be dropped.
          feedback: >-
            Dropping the last coordinate is only right when w = 1; in general the 2D point is
            (x/w, y/w), and with w = 0 there is none. The point (1, 1) is (1, 1, 1).
        - id: origin
          text: The origin (0, 0) of the plane, because its last coordinate is zero.
          feedback: >-
            The origin is (0, 0, 1), or any (0, 0, w) with w ≠ 0. A zero last coordinate does
            not make a point the origin: it sends it to infinity, here in the direction (1, 1).
        - id: undefined
          text: >-
            Nothing: w = 0 would mean dividing by zero, so (1, 1, 0) is not a valid
            homogeneous point.
          feedback: >-
            Only (0, 0, 0) is excluded. (1, 1, 0) is a valid homogeneous point with no Cartesian
            form: the point at infinity in the direction (1, 1), which homogeneous coordinates
            exist to include.
        - id: direction_vector
          text: Not a point at all, only the free vector (1, 1), which has no position.
          feedback: >-
            It does carry the direction (1, 1), but in the projective plane (1, 1, 0) is a point:
            the point at infinity where all lines of that direction meet.
    direction:
      type: direction
      label: the direction it lies in, as [x, y]
variants:
  fixed: true   # the option texts discuss this very point
