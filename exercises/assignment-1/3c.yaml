id: 3c
title: The camera's rotation from its axes
topic: general camera model
points: 2
kind: camera_rotation
prompt: |
  Given three unit vectors $\hat{x} = (x_1, x_2, x_3)$, $\hat{y} = (y_1, y_2, y_3)$ and
  $\hat{z} = (z_1, z_2, z_3)$, the camera's axes in world coordinates, write the rotation matrix
  $R$ describing the rotation of the camera with respect to the world.

  Write the 3x3 matrix as a list of rows in the symbols `x_1` … `z_3`.
symbols:
  x_1: []
  x_2: []
  x_3: []
  y_1: []
  y_2: []
  y_3: []
  z_1: []
  z_2: []
  z_3: []
params:
  x_axis: [x_1, x_2, x_3]
  y_axis: [y_1, y_2, y_3]
  z_axis: [z_1, z_2, z_3]
answer:
  type: matrix
variants:
  fixed: true   # symbols, no numbers
