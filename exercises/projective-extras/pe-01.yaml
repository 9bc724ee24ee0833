id: pe-01
title: The vanishing point of parallel lines
topic: projective geometry
points: 2
kind: formula
prompt: |
  A camera with intrinsic matrix $K = {{K}}$ looks along its own $Z$ axis (its coordinates are the
  world's). A family of parallel 3D lines has the direction $d = {{d}}$; one of them passes through
  $A = {{A}}$.

  Where in the image do the lines of this family meet (their vanishing point)? Write the point as
  `[x, y]`, in pixels.
declare:
  K: {type: matrix 3x3, doc: the camera's intrinsic matrix}
  d: {type: vector 3, doc: the direction shared by the lines}
  A: {type: vector 3, doc: a point of one of the lines}
params:
  K: [[800, 0, 320], [0, 800, 240], [0, 0, 1]]
  d: [1, -1, 2]
  A: [0, 1, 4]
answer:
  type: vector
  formula: dehom(K d)
mistakes:
  - name: projected_the_base_point
    formula: dehom(K A)
    credit: 0
    feedback: >-
      That is the image of the point A, which depends on which line of the family you take. The
      vanishing point is the image of the direction alone: the point at infinity [d; 0] projects
      to K d, the same for every line of the family.
  - name: projected_a_second_point
    formula: dehom(K (A + d))
    credit: 0
    feedback: >-
      That is the image of A + d, one more point of the line. The vanishing point is where the
      image of the line ends as the point runs to infinity: A + t d for t → ∞, whose image tends
      to K d (dehomogenised).
  - name: forgot_the_intrinsics
    formula: dehom(d)
    credit: 0.25
    feedback: >-
      You gave the vanishing point in normalised camera coordinates, (d_x/d_z, d_y/d_z). In pixels
      it is K d, dehomogenised: multiply by K first.
variants:
  draw:
    d: {entries: [{range: [-3, 3]}, {range: [-3, 3]}, {range: [1, 4]}]}
    A: {entries: [{range: [-3, 3]}, {range: [-3, 3]}, {range: [2, 8]}]}
  constraints:
    - nonzero: "entry(d, 1)^2 + entry(d, 2)^2"   # else every mistake lands on the principal point too
    - nonzero: "norm(cross(A, d))"                # A on the ray along d would project onto the answer
