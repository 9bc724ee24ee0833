id: pe-06
title: A homography from four correspondences
topic: projective geometry
points: 4
kind: formula
prompt: |
  A homography $H$ maps the corners of the unit square to four image points:
  $a_1 = {{a1}} \mapsto b_1 = {{b1}}$, $a_2 = {{a2}} \mapsto b_2 = {{b2}}$,
  $a_3 = {{a3}} \mapsto b_3 = {{b3}}$ and $a_4 = {{a4}} \mapsto b_4 = {{b4}}$.

  Find $H$ with the direct linear transform: each correspondence $(x, y) \mapsto (u, v)$ gives
  two rows of $A h = 0$, $(x, y, 1, 0, 0, 0, -ux, -uy, -u)$ and $(0, 0, 0, x, y, 1, -vx, -vy, -v)$,
  where $h$ lists $H$ row by row. Write $H$ as a list of rows; any nonzero multiple is accepted
  (scaling it so that $h_{33} = 1$ is usual).
declare:
  a1: vector 2
  a2: vector 2
  a3: vector 2
  a4: vector 2
  b1: vector 2
  b2: vector 2
  b3: vector 2
  b4: vector 2
params:
  a1: [0, 0]
  a2: [1, 0]
  a3: [1, 1]
  a4: [0, 1]
  b1: [1, 1]
  b2: [3, 1]
  b3: [4, 4]
  b4: [0, 3]
where:
  # two rows of the DLT system per correspondence
  u1: hcat(hom(a1)^T, 0*hom(a1)^T, -entry(b1, 1)*hom(a1)^T)
  v1: hcat(0*hom(a1)^T, hom(a1)^T, -entry(b1, 2)*hom(a1)^T)
  u2: hcat(hom(a2)^T, 0*hom(a2)^T, -entry(b2, 1)*hom(a2)^T)
  v2: hcat(0*hom(a2)^T, hom(a2)^T, -entry(b2, 2)*hom(a2)^T)
  u3: hcat(hom(a3)^T, 0*hom(a3)^T, -entry(b3, 1)*hom(a3)^T)
  v3: hcat(0*hom(a3)^T, hom(a3)^T, -entry(b3, 2)*hom(a3)^T)
  u4: hcat(hom(a4)^T, 0*hom(a4)^T, -entry(b4, 1)*hom(a4)^T)
  v4: hcat(0*hom(a4)^T, hom(a4)^T, -entry(b4, 2)*hom(a4)^T)
  A: vcat(u1, v1, u2, v2, u3, v3, u4, v4)
  H: reshape(null(A), 3, 3)
answer:
  type: matrix
  up_to_scale: true
  formula: H
mistakes:
  - name: mapped_the_other_way
    formula: inv(H)
    credit: 0.25
    feedback: >-
      Your matrix maps the b's to the a's: it is H⁻¹. Put the source point (x, y) in the rows'
      first entries and the target (u, v) in the products: (x, y, 1, 0, 0, 0, −ux, −uy, −u).
  - name: affine_from_three
    formula: "hcat(vcat(hcat(b2 - b1, b4 - b1), [0, 0]^T), hom(b1))"
    credit: 0
    feedback: >-
      You fitted an affine map to three of the corners (it sends the square to a parallelogram),
      so the fourth corner goes to the wrong place. A general quadrilateral needs the full
      homography: solve the eight DLT equations of all four correspondences.
detectors:
  transposed:
    feedback: >-
      You filled H column by column. The vector h lists H row by row: (h₁, h₂, h₃) is H's first
      row.
variants:
  draw:
    b1: {each: {range: [-1, 2]}, length: 2}
    b2: {entries: [{range: [3, 6]}, {range: [-1, 2]}]}
    b3: {entries: [{range: [3, 6]}, {range: [3, 6]}]}
    b4: {entries: [{range: [-1, 2]}, {range: [3, 6]}]}
  constraints:
    - not_collinear: [b1, b2, b3]
    - not_collinear: [b1, b2, b4]
    - not_collinear: [b1, b3, b4]
    - not_collinear: [b2, b3, b4]
    # a parallelogram is an affine image of the square, and affine_from_three would be right
    - nonzero: "norm(b1 + b3 - b2 - b4)"
