id: pe-05
title: Applying a homography to a point
topic: projective geometry
points: 2
kind: formula
prompt: |
  The homography $H = {{H}}$ maps points of one image plane to another. Where does it map the
  point $p = {{p}}$? Write the image point as `[x, y]`.
declare:
  H: matrix 3x3
  p: vector 2
params:
  H: [[1, 2, 0], [0, 1, 1], [1, 0, 2]]
  p: [2, 1]
where:
  q: H hom(p)
answer:
  type: vector
  formula: dehom(q)
mistakes:
  - name: did_not_divide
    formula: "[entry(q, 1), entry(q, 2)]"
    credit: 0.25
    feedback: >-
      You took the first two entries of H (x, y, 1) without dividing by the third. A homography
      acts on homogeneous coordinates: divide the result by its last entry, w.
  - name: transposed_the_homography
    formula: dehom(H^T hom(p))
    credit: 0
    feedback: >-
      You multiplied by Hᵀ: the point's coordinates must meet the rows of H. Compute H (x, y, 1)
      with each row of H dotted with (x, y, 1).
  - name: inverted_the_homography
    formula: dehom(inv(H) hom(p))
    credit: 0
    feedback: >-
      You applied H⁻¹, which maps the other way. The point p is in the first image: apply H itself.
variants:
  draw:
    p: {each: {range: [-3, 4]}, length: 2}
  constraints:
    - nonzero: "entry(q, 3)"                  # a point H sends to infinity has no image point
    - nonzero: "entry(q, 3) - 1"              # with w = 1, not dividing would be right
    - nonzero: "norm(dehom(q))"               # and so it would at the origin
    - nonzero: "entry(H^T hom(p), 3)"
    - nonzero: "entry(inv(H) hom(p), 3)"
