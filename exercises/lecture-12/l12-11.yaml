id: l12-11
title: The two equations of one correspondence
topic: camera calibration
points: 2
kind: dlt_equations
prompt: |
  In the lecture's calibration a world point $(X, Y, Z)$ and its image $(x, y)$ give
  $c_{h1} - x\,c_{h4} = 0$ and $c_{h2} - y\,c_{h4} = 0$, two linear equations in the twelve
  unknowns $p = (a_{11}, a_{12}, a_{13}, a_{14}, a_{21}, \dots, a_{24}, a_{41}, \dots, a_{44})$.
  For the world point ${{world}}$ imaged at ${{image}}$ give

  - `homogeneous`: the two rows this correspondence adds to $C p = 0$ (a $2 \times 12$ matrix,
    columns in the order of $p$);
  - `a44_fixed`: with $a_{44} = 1$, the two rows it adds to $D q = b$ (eleven coefficients of
    $q = (a_{11}, \dots, a_{43})$), each followed by its right-hand side, as a $2 \times 12$ matrix.

  Each row is one equation: the two may come in either order, and a row times any nonzero number
  (e.g. $-1$) is the same equation.
params:
  world: [2, 1, 3]
  image: [4, 5]
answer:
  parts:
    homogeneous: {type: equations, label: the two rows of C}
    a44_fixed: {type: equations, label: "the two rows of [D | b]"}
mistakes:
  - name: image_terms_sign
    part: homogeneous
    formula: [[world1, world2, world3, 1, 0, 0, 0, 0, "image1*world1", "image1*world2", "image1*world3", image1],
              [0, 0, 0, 0, world1, world2, world3, 1, "image2*world1", "image2*world2", "image2*world3", image2]]
    credit: 0.25
    feedback: >-
      The equation is ch1 − x·ch4 = 0: the terms in a41 … a44 come with −x (and −y in the second
      row), e.g. −xX for a41.
  - name: right_side_sign
    part: a44_fixed
    formula: [[world1, world2, world3, 1, 0, 0, 0, 0, "-image1*world1", "-image1*world2", "-image1*world3", "-image1"],
              [0, 0, 0, 0, world1, world2, world3, 1, "-image2*world1", "-image2*world2", "-image2*world3", "-image2"]]
    credit: 0.5
    feedback: >-
      With a44 = 1 the term −x·a44 = −x is known and moves to the right-hand side as +x: the
      right side is b = (x, y), not (−x, −y).
variants:
  draw:
    world: {each: {range: [-5, 5], exclude: [0]}, length: 3}
    image: {each: {range: [-6, 6], exclude: [0]}, length: 2}   # x = y = 0 would hide both sign mistakes
