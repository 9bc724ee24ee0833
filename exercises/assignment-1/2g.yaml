id: 2g
title: What a transformation matrix does (2)
topic: modeling transformations
points: 2
kind: identify_transform
prompt: |
  Let $M$ be a 2D transformation matrix in homogeneous coordinates,
  $M = {{M}}$. What is the effect of
  applying $M$ to a point $P$?

  Answer with the type of transform and its parameters, e.g.
  `{transform: rotation, parameters: [30]}` (an angle in degrees), `{transform: translation,
  parameters: [tx, ty]}` or `{transform: scaling, parameters: [sx, sy]}`.
params:
  M: [[1, 0, 1], [0, 1, 2], [0, 0, 1]]
answer:
  parts:
    transform:
      type: choice
      label: the type of transform
      options:
        - id: translation
          text: a translation by (tx, ty)
          feedback: A translation keeps the upper-left 2x2 block the identity and puts (tx, ty) in the last column.
        - id: scaling
          text: a scaling by (sx, sy) about the origin
          feedback: A scaling has sx and sy on the diagonal and nothing in the last column.
        - id: rotation
          text: a rotation about the origin
          feedback: A rotation's upper-left block is [[cos θ, −sin θ], [sin θ, cos θ]].
        - id: rigid
          text: a rotation by a nonzero angle followed by a translation
          feedback: That needs a rotation block other than the identity and a nonzero last column.
        - id: identity
          text: nothing (the identity)
          feedback: The identity has ones on the diagonal and nothing else.
        - id: affine
          text: a shear, or another affine map that is no single translation, scaling or rotation
          feedback: Look for a pattern first; this matrix is one of the elementary transforms.
        - id: projective
          text: a projective transform whose last row is not (0, 0, 1)
          feedback: A projective transform changes the last row from (0, 0, 1).
    parameters:
      type: vector
      label: its parameters
variants:
  draw:
    M: {rows: [[1, 0, {range: [-6, 6], exclude: [0]}], [0, 1, {range: [-6, 6], exclude: [0]}], [0, 0, 1]]}
