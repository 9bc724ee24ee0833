id: l12-20
title: Composing the camera matrix from its parameters
topic: camera calibration
points: 3
kind: compose_camera
prompt: |
  A camera has focal length $f = {{f}}$ mm and pixels $s_x = 0.02$ mm wide and $s_y = 0.025$ mm
  high; the image centre is $(o_x, o_y) = ({{o_x}}, {{o_y}})$ pixels. Its pose is $P_c = R\,P_w + T$
  with $R = {{R}}$ and
  $T = {{T}}$ mm. With the lecture's $x_{im} = -x/s_x + o_x$, $y_{im} = -y/s_y + o_y$ give

  - `f_x`, `f_y`: the focal length in pixels along x and along y;
  - `M_int`: $\begin{bmatrix} -f_x & 0 & o_x \\ 0 & -f_y & o_y \\ 0 & 0 & 1 \end{bmatrix}$ with these numbers;
  - `M`: $M = M_{int}\,[R \mid T]$, the $3 \times 4$ camera matrix. The question fixes its scale
    (last row $(r_3^T, T_z)$), so give it exactly.
params:
  f: 16
  s_x: 0.02
  s_y: 0.025
  o_x: 320
  o_y: 240
  R: [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
  T: [0, 100, 500]
answer:
  parts:
    f_x: {type: number, label: f_x (pixels)}
    f_y: {type: number, label: f_y (pixels)}
    M_int: {type: matrix, label: M_int}
    M: {type: matrix, label: "M = M_int [R | T]"}
mistakes:
  - name: pixel_size_inverted_f_x
    part: f_x
    formula: "f*s_x"
    credit: 0
    feedback: >-
      s_x is the size of a pixel in mm, so a length in mm divided by s_x is a length in pixels:
      f_x = f/s_x, not f·s_x.
  - name: pixel_size_inverted_f_y
    part: f_y
    formula: "f*s_y"
    credit: 0
    feedback: "f_y = f/s_y: divide the focal length by the pixel height."
  - name: pixel_size_inverted_M_int
    part: M_int
    formula: [["-f*s_x", 0, o_x], [0, "-f*s_y", o_y], [0, 0, 1]]
    credit: 0.25
    feedback: "The focal lengths in pixels are f/s_x and f/s_y, not f·s_x and f·s_y."
  - name: image_axes_not_flipped
    part: M_int
    formula: [["f/s_x", 0, o_x], [0, "f/s_y", o_y], [0, 0, 1]]
    credit: 0.5
    feedback: >-
      In the lecture's model x_im = −x/s_x + o_x: the first two diagonal entries are −f_x and
      −f_y (OpenCV's K has +f_x, +f_y because its image axes point the other way).
  - name: transposed_rotation
    part: M
    params: {R: [[R11, R21, R31], [R12, R22, R32], [R13, R23, R33]]}   # Rᵀ in place of R
    credit: 0.25
    feedback: >-
      You used Rᵀ: [R | T] takes world to camera coordinates, with the rows of R as given.
variants:
  draw:
    f: {choices: [8, 12, 16, 20, 24]}   # mm; with the fixed pixel sizes f_x = 50 f and f_y = 40 f
    o_x: {choices: [320, 400, 512]}
    o_y: {choices: [240, 300, 384]}
    # quarter turns that keep M in integers; none symmetric, or transposed_rotation would be right
    R: {choices: [[[1, 0, 0], [0, 0, -1], [0, 1, 0]], [[1, 0, 0], [0, 0, 1], [0, -1, 0]],
                  [[0, 0, 1], [1, 0, 0], [0, 1, 0]], [[0, 1, 0], [0, 0, 1], [1, 0, 0]]]}
    T: {entries: [{range: [-200, 200], step: 50}, {range: [-200, 200], step: 50}, {range: [300, 1000], step: 100}]}
