student: answer-key
answers:
  # 3D transformations
  l12-01:
    matrix: [[1, 0, 0, 2], [0, 1, 0, -3], [0, 0, 1, 5], [0, 0, 0, 1]]
    inverse: [[1, 0, 0, -2], [0, 1, 0, 3], [0, 0, 1, -5], [0, 0, 0, 1]]
  l12-02:
    matrix: [[2, 0, 0, 0], [0, 4, 0, 0], [0, 0, 1/2, 0], [0, 0, 0, 1]]
    inverse: [[1/2, 0, 0, 0], [0, 1/4, 0, 0], [0, 0, 2, 0], [0, 0, 0, 1]]
  l12-03:
    matrix: [[sqrt(3)/2, -1/2, 0, 0], [1/2, sqrt(3)/2, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    inverse: [[sqrt(3)/2, 1/2, 0, 0], [-1/2, sqrt(3)/2, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
  l12-04:
    matrix: [[sqrt(2)/2, 0, sqrt(2)/2, 0], [0, 1, 0, 0], [-sqrt(2)/2, 0, sqrt(2)/2, 0], [0, 0, 0, 1]]
    inverse: [[sqrt(2)/2, 0, -sqrt(2)/2, 0], [0, 1, 0, 0], [sqrt(2)/2, 0, sqrt(2)/2, 0], [0, 0, 0, 1]]
  l12-05:
    dots: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    orthonormal: "yes"
    inverse: [[2/3, 2/3, -1/3], [-1/3, 2/3, 2/3], [2/3, -1/3, 2/3]]
    determinant: 1
  l12-06: {orthonormal: "no", inverse: [[1, -1, 0], [0, 1, 0], [0, 0, 1]]}
  l12-07: {rotation: "[[0, 0, 1], [sqrt(2)/2, sqrt(2)/2, 0], [-sqrt(2)/2, sqrt(2)/2, 0]]"}
  l12-08: {small_angle: "[[1, -pi/60, pi/90], [pi/60, 1, -pi/180], [-pi/90, pi/180, 1]]"}
  # Perspective projection and the camera chain
  l12-09:
    matrix: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, -1/50, 1]]
    homogeneous: [100, 200, 1050, -20]
    image: [-5, -10]
  l12-10: {homogeneous: [3, 3, 3, -1/2], image: [-6, -6]}
  # Calibration
  l12-11:
    homogeneous: [[2, 1, 3, 1, 0, 0, 0, 0, -8, -4, -12, -4], [0, 0, 0, 0, 2, 1, 3, 1, -10, -5, -15, -5]]
    a44_fixed: [[2, 1, 3, 1, 0, 0, 0, 0, -8, -4, -12, 4], [0, 0, 0, 0, 2, 1, 3, 1, -10, -5, -15, 5]]
  l12-12: {equations: 10, unknowns: 11, minimum_points: 6, enough: "no", why: underdetermined}
  l12-13: [[2, 0, 0, 1], [0, 2, 0, 1], [0, 0, 1, 1]]
  l12-14: "[[sqrt(3)/3, 0, 0, sqrt(3)/6], [0, sqrt(3)/3, 0, sqrt(3)/6], [0, 0, sqrt(3)/6, sqrt(3)/6]]"
  l12-15:
    - [0.454062, -1.038487, -0.2153301, 327.5166]
    - [-0.5947942, -0.5478502, 0.7364845, 269.2812]
    - [-0.000839991, -0.000775040, -0.000669015, 1]
  l12-16: {f_x: 808.82, f_y: 788.40, o_x: 323.58, o_y: 246.03, centre: [484.74, 452.21, 362.24]}
  # The camera from its matrix
  l12-17: [320, -550, -640]
  l12-18: {centre: [320, -550, -640], facing: [-1, 2, 2]}
  l12-19:
    scale: 3
    sigma: -1
    T_z: 900
    r3: [-1/3, 2/3, 2/3]
    o_x: 320
    o_y: 240
    f_x: 800
    f_y: 600
    r1: [2/3, -1/3, 2/3]
    r2: [2/3, 2/3, -1/3]
    T_x: 30
    T_y: -60
  l12-20:
    f_x: 800
    f_y: 640
    M_int: [[-800, 0, 320], [0, -640, 240], [0, 0, 1]]
    M: [[-800, 320, 0, 160000], [0, 240, 640, 56000], [0, 1, 0, 500]]
  l12-21: {centre: [1200, -300, 430], height: 430, heading: 157.38, tilt: -8.171}

explanations:
  l12-01: |
    A translation adds $(d_x, d_y, d_z)$, which in homogeneous coordinates is the last column of
    $T = \begin{bmatrix} 1 & 0 & 0 & 2 \\ 0 & 1 & 0 & -3 \\ 0 & 0 & 1 & 5 \\ 0 & 0 & 0 & 1 \end{bmatrix}$.
    Its inverse translates back by $(-2, 3, -5)$; multiplying the two gives the identity.
  l12-02: |
    $S = \mathrm{diag}(S_x, S_y, S_z, 1) = \mathrm{diag}(2, 4, 1/2, 1)$, and its inverse divides by
    each factor: $S^{-1} = \mathrm{diag}(1/2, 1/4, 2, 1)$, so $S^{-1} S = I$.
  l12-03: |
    Counter-clockwise about $z$: $x' = x\cos\theta - y\sin\theta$, $y' = x\sin\theta + y\cos\theta$,
    $z' = z$. With $\cos 30° = \sqrt3/2$, $\sin 30° = 1/2$ the rows are
    $(\sqrt3/2, -1/2, 0, 0)$, $(1/2, \sqrt3/2, 0, 0)$, $(0, 0, 1, 0)$, $(0, 0, 0, 1)$. The inverse is
    the transpose (rows become columns), the rotation by $-30°$: $R^T R = I$ because
    $\cos^2\theta + \sin^2\theta = 1$ and the cross terms cancel.
  l12-04: |
    About $y$, $z$ turns towards $x$: $x' = x\cos\beta + z\sin\beta$, $z' = -x\sin\beta + z\cos\beta$,
    so the rows are $(\cos\beta, 0, \sin\beta, 0)$, $(0, 1, 0, 0)$, $(-\sin\beta, 0, \cos\beta, 0)$,
    $(0, 0, 0, 1)$ with $\cos 45° = \sin 45° = \sqrt2/2$. The inverse is the transpose.
  l12-05: |
    Row 1 · row 1 $= (4 + 1 + 4)/9 = 1$, and likewise for rows 2 and 3; row 1 · row 2
    $= (4 - 2 - 2)/9 = 0$, row 1 · row 3 $= (-2 - 2 + 4)/9 = 0$, row 2 · row 3 $= (-2 + 4 - 2)/9 = 0$.
    So $R R^T = I$: $R$ is orthonormal (`yes`), its inverse is $R^T$, and $\det R = 1$ (a proper
    rotation, no mirror).
  l12-06: |
    Row 1 · row 1 $= 2 \ne 1$ and row 1 · row 2 $= 1 \ne 0$, so $A$ is not orthonormal (`no`) and
    $A^T$ is not its inverse. $A$ adds $y$ to $x$; the inverse subtracts it:
    $A^{-1} = \begin{bmatrix} 1 & -1 & 0 \\ 0 & 1 & 0 \\ 0 & 0 & 1 \end{bmatrix}$.
  l12-07: |
    $R_x(90°)$ has rows $(1, 0, 0)$, $(0, 0, -1)$, $(0, 1, 0)$; $R_y(45°)$ rows
    $(c, 0, c)$, $(0, 1, 0)$, $(-c, 0, c)$ with $c = \sqrt2/2$; $R_z(90°)$ rows $(0, -1, 0)$,
    $(1, 0, 0)$, $(0, 0, 1)$. Then $R_y R_x$ has rows $(c, c, 0)$, $(0, 0, -1)$, $(-c, c, 0)$, and
    $R = R_z (R_y R_x)$ has rows $(0, 0, 1)$, $(c, c, 0)$, $(-c, c, 0)$.
  l12-08: |
    In radians $\alpha = \pi/180$, $\beta = 2\pi/180 = \pi/90$, $\gamma = 3\pi/180 = \pi/60$, so the
    small-angle matrix is
    $\begin{bmatrix} 1 & -\pi/60 & \pi/90 \\ \pi/60 & 1 & -\pi/180 \\ -\pi/90 & \pi/180 & 1 \end{bmatrix}
    \approx \begin{bmatrix} 1 & -0.0524 & 0.0349 \\ 0.0524 & 1 & -0.0175 \\ -0.0349 & 0.0175 & 1 \end{bmatrix}$.
  l12-09: |
    $P$ is the identity with last row $(0, 0, -1/f, 1) = (0, 0, -1/50, 1)$. Then
    $C_h = (100, 200, 1050, 1 - 1050/50) = (100, 200, 1050, -20)$ and the image point is
    $(100/(-20), 200/(-20)) = (-5, -10)$, which is $fX/(f - Z) = 5000/(50 - 1050)$: the image of a
    point beyond the lens is inverted.
  l12-10: |
    $G$: $W - G_0 = (4, 3, 3)$. $R_\theta$ with $\theta = 90°$ maps $(x, y, z) \mapsto (y, -x, z)$:
    $(3, -4, 3)$. $R_\alpha$ with $\alpha = 90°$ maps $(x, y, z) \mapsto (x, z, -y)$: $(3, 3, 4)$.
    $C$: minus $(0, 0, 1)$ gives $(3, 3, 3)$. The perspective matrix with $f = 2$ gives
    $C_h = (3, 3, 3, 1 - 3/2) = (3, 3, 3, -1/2)$, and the image is $(3/(-1/2), 3/(-1/2)) = (-6, -6)$.
  l12-11: |
    $c_{h1} - x c_{h4} = 0$ reads
    $a_{11}X + a_{12}Y + a_{13}Z + a_{14} - a_{41}xX - a_{42}xY - a_{43}xZ - a_{44}x = 0$; with
    $(X, Y, Z) = (2, 1, 3)$ and $x = 4$ the row is $(2, 1, 3, 1, 0, 0, 0, 0, -8, -4, -12, -4)$; the
    $y$ row (with $y = 5$) is $(0, 0, 0, 0, 2, 1, 3, 1, -10, -5, -15, -5)$. With $a_{44} = 1$ the last
    term $-x$ moves to the right side as $+x$: the rows of $D$ are the first eleven entries and
    $b = (4, 5)$. Each row is an equation, so the two may come in either order and each may be
    multiplied by any nonzero number (its negative, say) without changing it.
  l12-12: |
    Each correspondence gives two equations (one from $x$, one from $y$), so 5 points give 10. The
    camera matrix has 12 entries, but $C p = 0$ is homogeneous: any multiple of a solution is one,
    so one entry can be fixed ($a_{44} = 1$), leaving 11 unknowns. $2n \ge 11$ needs $n \ge 6$;
    five points are not enough (`no`, `underdetermined`).
  l12-13: |
    The images of $(0, 0, 0)$, $(1, 0, 0)$, $(0, 1, 0)$ are $(1, 1)$, $(3, 1)$, $(1, 3)$: $x = (2X + 1)/w$,
    $y = (2Y + 1)/w$, and the top face is imaged at half the size, so $w = Z + 1$. With $a_{44} = 1$,
    $M = \begin{bmatrix} 2 & 0 & 0 & 1 \\ 0 & 2 & 0 & 1 \\ 0 & 0 & 1 & 1 \end{bmatrix}$, which solves
    all 16 equations exactly (the least squares of the lecture, $q = (D^TD)^{-1}D^Tb$, finds it).
    Any nonzero multiple is the same camera.
  l12-14: |
    The twelve entries of l12-13's matrix have squared norm $4 + 1 + 4 + 1 + 1 + 1 = 12$, so the unit
    vector is $M/\sqrt{12} = M/(2\sqrt3)$: $2/(2\sqrt3) = \sqrt3/3$ and $1/(2\sqrt3) = \sqrt3/6$; its
    $a_{44} = \sqrt3/6 > 0$, the sign asked for.
  l12-15: |
    Fix $a_{44} = 1$: each point gives the rows
    $(X, Y, Z, 1, 0, 0, 0, 0, -xX, -xY, -xZ)$ and $(0, 0, 0, 0, X, Y, Z, 1, -yX, -yY, -yZ)$ of $D$ with
    right sides $x$ and $y$. The 60 points give a $120 \times 11$ system; $q = (D^TD)^{-1}D^Tb$ (e.g.
    `numpy.linalg.lstsq(D, b)`) gives the matrix of the key. The noise of 0.5 px makes the entries
    uncertain by up to about 4 % (three standard deviations over 2,000 simulated noise draws), so
    the tolerance is 4 %: the unit-norm solution rescaled to $a_{44} = 1$ agrees as well.
  l12-16: |
    Decompose the matrix of l12-15: divide by $\|(m_{31}, m_{32}, m_{33})\|$, take $\sigma = +1$
    ($m_{34} > 0$ and the origin is in front), $o_x = q_1\cdot q_3 \approx 323.6$, $o_y = q_2\cdot q_3 \approx 246.0$,
    $f_x = \sqrt{q_1\cdot q_1 - o_x^2} \approx 808.8$, $f_y \approx 788.4$, and the centre from the
    null space of $M$ (solve $M (X, Y, Z, 1)^T = 0$), $\approx (484.74, 452.21, 362.24)$ mm; $-R^T T$
    with the decomposed $R$, which the noise leaves not quite orthonormal, lands 0.01 mm away. The camera that made the data had
    $f_x = 800$, $f_y = 780$, $(o_x, o_y) = (320, 240)$ and stood at $(480, 450, 360)$: the noise of
    0.5 px moves the estimates by a few pixels and millimetres, inside the tolerances (three
    standard deviations of each estimate under that noise).
  l12-17: |
    The camera centre is the world point with camera coordinates 0: $R\,C + T = 0$, so
    $C = -R^{-1} T = -R^T T$. $R^T T = \frac13 (2\cdot30 + 2\cdot(-60) - 900,\
    -30 + 2\cdot(-60) + 2\cdot900,\ 2\cdot30 + 60 + 2\cdot900) = (-320, 550, 640)$, so
    $C = (320, -550, -640)$.
  l12-18: |
    Solve $M (X, Y, Z, 1)^T = 0$: the third row gives $X - 2Y - 2Z = 2700$; with the other two rows the
    solution is $(320, -550, -640)$ (check: $320 + 1100 + 1280 = 2700$). Each back-projected ray
    passes through this point, so it is where they meet. The plane $c_{h4} = 0$ is
    $X - 2Y - 2Z - 2700 = 0$ (the plane through the lens parallel to the image plane), with normal
    $\pm(1, -2, -2)$ along the optical axis. A point in front of the camera has $c_{h4} > 0$ when the
    normal points at it; the world origin is in front, and its $c_{h4} = a_{44} = -2700 < 0$, so
    $(1, -2, -2)$ points behind the camera and the camera looks along $(-1, 2, 2)$.
  l12-19: |
    $|\gamma| = \|(\hat m_{31}, \hat m_{32}, \hat m_{33})\| = \sqrt{1 + 4 + 4} = 3$, because $r_3$ is a
    unit vector; divided by 3 the last row is $(1/3, -2/3, -2/3, -900)$. The origin
    is in front, so $T_z = \sigma m_{34} > 0$ and $\sigma = -1$: $T_z = 900$,
    $r_3 = -(1/3, -2/3, -2/3) = (-1/3, 2/3, 2/3)$. With $q_1 = (640, -480, 320)$,
    $q_2 = (480, 240, -360)$, $q_3 = (1/3, -2/3, -2/3)$: $o_x = q_1\cdot q_3 = 320$,
    $o_y = q_2\cdot q_3 = 240$, $f_x = \sqrt{q_1\cdot q_1 - o_x^2} = \sqrt{742400 - 102400} = 800$,
    $f_y = \sqrt{417600 - 57600} = 600$. Then $r_1 = \sigma(o_x q_3 - q_1)/f_x = (2/3, -1/3, 2/3)$,
    $r_2 = \sigma(o_y q_3 - q_2)/f_y = (2/3, 2/3, -1/3)$, $T_x = \sigma(o_x m_{34} - m_{14})/f_x = 30$,
    $T_y = \sigma(o_y m_{34} - m_{24})/f_y = -60$.
  l12-20: |
    $f_x = f/s_x = 16/0.02 = 800$ px and $f_y = 16/0.025 = 640$ px, so
    $M_{int} = \begin{bmatrix} -800 & 0 & 320 \\ 0 & -640 & 240 \\ 0 & 0 & 1 \end{bmatrix}$. With
    $[R \mid T]$ of rows $(1, 0, 0, 0)$, $(0, 0, -1, 100)$, $(0, 1, 0, 500)$:
    $M = M_{int}[R \mid T]$ has rows $(-800, 320, 0, 160000)$, $(0, 240, 640, 56000)$,
    $(0, 1, 0, 500)$.
  l12-21: |
    The centre solves $M (X, Y, Z, 1)^T = 0$: $(1200, -300, 430)$, so the camera stood 430 feet above
    sea level. The plane $c_{h4} = 0$ has normal $\pm(-2340, 975, -364) = \pm 13\,(-180, 75, -28)$; the
    landmark at the origin gives $c_{h4} = a_{44} = 3257020 > 0$, so the sign as printed points into
    the scene. Its heading is $\operatorname{atan2}(75, -180) = 180° - \operatorname{atan}(5/12)
    \approx 157.4°$ (north of west) and its tilt $\operatorname{atan2}(-28, 195) \approx -8.17°$
    ($\sqrt{180^2 + 75^2} = 195$): the camera looked slightly down at the city. (Decomposed, $M$ has
    $f_x = f_y = 1500$ px and $(o_x, o_y) = (960, 540)$, the middle of the 1920 × 1080 frame, and
    the landmark is imaged at $(a_{14}/a_{44}, a_{24}/a_{44}) \approx (742, 837)$, inside it.)
