id: w1a
title: Projecting a point
topic: geometric image formation
points: 2
kind: pinhole_projection
prompt: |
  A camera has focal length $f = {{f}}$. Project the point $P = {{P}}$, given in camera
  coordinates, onto the image plane in front of the centre of projection.

  Write the point as `[x, y]`.
params:
  f: 4
  P: [2, -1, 2]
  plane: front
answer:
  type: vector
mistakes:
  - name: image_plane_behind
    params: {plane: behind}
    credit: 0.5
    feedback: >-
      You projected onto the plane behind the centre of projection, which flips both signs.
      In front of it, x = fX/Z and y = fY/Z.
  - name: focal_length_forgotten
    formula: ["X/Z", "Y/Z"]
    credit: 0
    feedback: >-
      You divided by the depth but did not multiply by the focal length: x = fX/Z.
variants:
  draw:
    f: {range: [2, 12]}
    P: {entries: [{range: [-5, 5]}, {range: [-5, 5]}, {range: [1, 6]}]}
  constraints:
    - nonzero: "X^2 + Y^2"
