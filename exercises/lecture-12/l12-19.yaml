id: l12-19
title: Decomposing a camera matrix step by step
topic: camera calibration
points: 6
kind: decompose_camera
prompt: |
  In the lecture's model $P_c = R\,P_w + T$, $x_{im} = -x/s_x + o_x$, $y_{im} = -y/s_y + o_y$, and
  with $f_x = f/s_x$, $f_y = f/s_y$ the camera matrix is
  $$M = \begin{bmatrix} -f_x r_1^T + o_x r_3^T & -f_x T_x + o_x T_z \\ -f_y r_2^T + o_y r_3^T & -f_y T_y + o_y T_z \\ r_3^T & T_z \end{bmatrix}$$
  ($r_i^T$ the rows of $R$). A calibration recovered it up to a factor $\gamma$:
  $$\hat M = {{M}} = \gamma M.$$
  The world origin is in front of the camera ($T_z > 0$). Write $q_1, q_2, q_3$ for the first
  three entries of the rows of $\hat M / |\gamma|$. Give the steps:

  - `scale`: $|\gamma| = \|(\hat m_{31}, \hat m_{32}, \hat m_{33})\|$, since $r_3$ is a unit vector;
    `sigma`: the sign $\sigma$ of $\gamma$ (`1` or `-1`);
  - `T_z`, `r3`: the third row;
  - `o_x` $= q_1 \cdot q_3$, `o_y` $= q_2 \cdot q_3$;
  - `f_x` $= \sqrt{q_1 \cdot q_1 - o_x^2}$, `f_y`;
  - `r1`, `r2`: the first two rows of $R$ (as `[r11, r12, r13]`);
  - `T_x`, `T_y`.

  Answer each step by name; you may answer any of them, and each earns its share of the points.
params:
  M: [[1920, -1440, 960, -792000], [1440, 720, -1080, -756000], [1, -2, -2, -2700]]
  origin: front
answer:
  parts:
    scale: {type: number, label: "|γ| = ‖(m̂31, m̂32, m̂33)‖"}
    sigma: {type: number, label: the sign σ}
    T_z: {type: number, label: T_z, uses: [scale, sigma]}
    r3: {type: vector, label: r3, uses: [scale, sigma]}
    o_x: {type: number, label: o_x, uses: [scale]}
    o_y: {type: number, label: o_y, uses: [scale]}
    f_x: {type: number, label: f_x, uses: [scale, o_x]}
    f_y: {type: number, label: f_y, uses: [scale, o_y]}
    r1: {type: vector, label: r1, uses: [scale, sigma, o_x, f_x]}
    r2: {type: vector, label: r2, uses: [scale, sigma, o_y, f_y]}
    T_x: {type: number, label: T_x, uses: [scale, sigma, o_x, f_x]}
    T_y: {type: number, label: T_y, uses: [scale, sigma, o_y, f_y]}
mistakes:
  - name: sigma_wrong_sigma
    part: sigma
    params: {origin: behind}
    credit: 0
    feedback: >-
      Your sign σ is wrong. T_z = σ m̂34/|γ| must be positive, since the world origin is in front
      of the camera: σ is the sign of your M̂'s m̂34, and it multiplies T_z, r3, r1, r2, T_x
      and T_y.
  - name: sigma_wrong_T_z
    part: T_z
    params: {origin: behind}
    credit: 0
    feedback: >-
      Your sign σ is wrong. T_z = σ m̂34/|γ| must be positive, since the world origin is in front
      of the camera: σ is the sign of your M̂'s m̂34, and it multiplies T_z, r3, r1, r2, T_x
      and T_y.
  - name: sigma_wrong_r3
    part: r3
    params: {origin: behind}
    credit: 0
    feedback: >-
      Your sign σ is wrong. T_z = σ m̂34/|γ| must be positive, since the world origin is in front
      of the camera: σ is the sign of your M̂'s m̂34, and it multiplies T_z, r3, r1, r2, T_x
      and T_y.
  - name: sigma_wrong_r1
    part: r1
    params: {origin: behind}
    credit: 0
    feedback: >-
      Your sign σ is wrong. T_z = σ m̂34/|γ| must be positive, since the world origin is in front
      of the camera: σ is the sign of your M̂'s m̂34, and it multiplies T_z, r3, r1, r2, T_x
      and T_y.
  - name: sigma_wrong_r2
    part: r2
    params: {origin: behind}
    credit: 0
    feedback: >-
      Your sign σ is wrong. T_z = σ m̂34/|γ| must be positive, since the world origin is in front
      of the camera: σ is the sign of your M̂'s m̂34, and it multiplies T_z, r3, r1, r2, T_x
      and T_y.
  - name: sigma_wrong_T_x
    part: T_x
    params: {origin: behind}
    credit: 0
    feedback: >-
      Your sign σ is wrong. T_z = σ m̂34/|γ| must be positive, since the world origin is in front
      of the camera: σ is the sign of your M̂'s m̂34, and it multiplies T_z, r3, r1, r2, T_x
      and T_y.
  - name: sigma_wrong_T_y
    part: T_y
    params: {origin: behind}
    credit: 0
    feedback: >-
      Your sign σ is wrong. T_z = σ m̂34/|γ| must be positive, since the world origin is in front
      of the camera: σ is the sign of your M̂'s m̂34, and it multiplies T_z, r3, r1, r2, T_x
      and T_y.
  - name: scale_squared
    part: scale
    formula: "scale^2"
    credit: 0.25
    feedback: >-
      m̂31² + m̂32² + m̂33² is |γ|² (r3 is a unit vector); the scale is its square root,
      |γ| = sqrt(m̂31² + m̂32² + m̂33²).
  - name: o_x_before_normalising
    part: o_x
    formula: "o_x*scale^2"
    credit: 0.25
    feedback: >-
      Divide M̂ by |γ| first: o_x = q1·q3 holds for the rows of M̂/|γ|, in which r3 is a unit vector.
  - name: o_y_before_normalising
    part: o_y
    formula: "o_y*scale^2"
    credit: 0.25
    feedback: >-
      Divide M̂ by |γ| first: o_y = q2·q3 holds for the rows of M̂/|γ|.
  - name: f_x_without_o_x
    part: f_x
    formula: "sqrt(f_x^2 + o_x^2)"
    credit: 0.25
    feedback: "q1·q1 = f_x² + o_x²: subtract o_x² before taking the root."
  - name: f_y_without_o_y
    part: f_y
    formula: "sqrt(f_y^2 + o_y^2)"
    credit: 0.25
    feedback: "q2·q2 = f_y² + o_y²: subtract o_y² before taking the root."
variants:
  draw:
    # four consistent cameras γ M_int [R | T] (γ = ±3, R in thirds, T in multiples of 30), so every
    # step comes out exact: the printed one (f = 800, 600; o = 320, 240; T = (30, −60, 900); γ = −3),
    # (800, 800; 400, 300; (−60, 30, 1200); 3), (640, 480; 320, 240; (90, 60, 600); −3) and
    # (1000, 900; 512, 384; (−30, −90, 1500); 3)
    M: {choices: [[[1920, -1440, 960, -792000], [1440, 720, -1080, -756000], [1, -2, -2, -2700]],
                  [[-800, -2000, 1600, 1584000], [1400, -1900, -1000, 1008000], [2, -1, 2, 3600]],
                  [[1600, -640, -1280, -403200], [1200, 960, 480, -345600], [1, 2, -2, -1800]],
                  [[-2024, -2512, -976, 2394000], [1032, -2184, 1668, 1971000], [-2, -1, 2, 4500]]]}
