id: l12-09
title: The perspective matrix
topic: perspective projection
points: 3
kind: perspective_projection
prompt: |
  In the lecture's pinhole model the image plane is the plane $z = 0$ and the lens is at
  $(0, 0, f)$, and a world point $(X, Y, Z)$ is imaged at $x = fX/(f - Z)$, $y = fY/(f - Z)$.
  With homogeneous coordinates $(kX, kY, kZ, k)$ this becomes a $4 \times 4$ matrix, the identity
  except for its last row.

  Let $f = {{f}}$ and $W = {{P}}$. Give

  - `matrix`: the perspective matrix $P$ (its last row holds $-1/f$);
  - `homogeneous`: $C_h = P\,(X, Y, Z, 1)^T$, four entries (any nonzero multiple is accepted);
  - `image`: the image point $(x, y) = (c_{h1}/c_{h4},\ c_{h2}/c_{h4})$.
params:
  f: 50
  P: [100, 200, 1050]
answer:
  parts:
    matrix: {type: matrix, label: the perspective matrix P}
    homogeneous: {type: homogeneous, label: "C_h = P (X, Y, Z, 1)", uses: [matrix]}
    image: {type: vector, label: "the image point (x, y)", uses: [homogeneous]}
mistakes:
  - name: pinhole_without_lens_offset
    part: image
    formula: ["f*X/Z", "f*Y/Z"]
    credit: 0.25
    feedback: >-
      x = fX/Z is the model with the origin at the lens. Here the origin is on the image plane
      and the lens is at distance f from it, so the depth is Z − f: x = fX/(f − Z).
  - name: minus_sign_lost
    part: image
    formula: ["f*X/(Z - f)", "f*Y/(Z - f)"]
    credit: 0.25
    feedback: >-
      The image of a point beyond the lens is inverted: ch4 = 1 − Z/f is negative here, and
      x = fX/(f − Z) has the opposite sign of X.
  - name: plus_one_over_f
    part: matrix
    formula: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, "1/f", 1]]
    credit: 0.25
    feedback: >-
      The last row is (0, 0, −1/f, 1), so that ch4 = k − kZ/f and x = kX/(k − kZ/f) = fX/(f − Z).
variants:
  draw:
    f: {choices: [10, 20, 25, 40, 50]}
    P: {entries: [{range: [-300, 300], step: 50, exclude: [0]}, {range: [-300, 300], step: 50, exclude: [0]},
                  {range: [100, 1200], step: 50}]}
  constraints:
    - positive: "Z - f"       # beyond the lens, as printed: the image is inverted
    - nonzero: "2*Z - f"      # at Z = f/2, fX/Z = fX/(f − Z) and pinhole_without_lens_offset would be right
