student: answer-key
answers:
  # 1 Geometric image formation
  1a: [30, 20]
  1b: {difference: inverted, physical: behind, justification: equivalent}
  1c: {focal_length: bigger, distance: smaller}
  1d: {homogeneous: [1, 1, 1], another: [2, 2, 2]}
  1e: "(1/2, 1/2)"
  1f: {meaning: point_at_infinity, direction: [1, 1]}
  1g: up_to_scale
  1h: {M: 3x4, K: 3x3, I: 3x3, "0": 3x1}
  1i: [9/5, 23/5]
  # 2 Modeling transformations
  2a: [3, 4]
  2b: [2, 2]
  2c: [0, "√2"]
  2d: [2, 2 - sqrt(2)]
  2e: T R
  2f: {transform: scaling, parameters: [3, 2]}
  2g: {transform: translation, parameters: [1, 2]}
  2h: [[1/3, 0, 0], [0, 1/2, 0], [0, 0, 1]]
  2i: "T(-1, -2) R(-45)"
  2j: [-3, 1]
  2k: [34/29, 85/29]
  # 3 General camera model
  3a: [pixel_units, world_frame]
  3b: "R^T (P - T)"
  3c: [[x_1, y_1, z_1], [x_2, y_2, z_2], [x_3, y_3, z_3]]
  3d: {R_star: inverse_rotation, T_star: world_origin}
  3e: [[k_u, 0, 512], [0, k_v, 512], [0, 0, 1]]
  3f: {intrinsic: [K], extrinsic: [R, T]}
  3g: axes_not_perpendicular
  3h: {model: radial_scaling, complication: non_linear}
  3i: {weak_perspective: common_depth, affine: linear_map}
  # 4 Color and photometric image formation
  4a: {radiance: per_solid_angle, irradiance: incident_per_area}
  4b: "L*(pi/4)*(d/f)^2*cos(alpha)^4"
  4c: reflected_fraction
  4d: three_cones
  4e: greys
  4f: colour_matching
  4g: {use: luminance, Y: 0.17697}
  4h: [perceptually_uniform, separate_lightness]

explanations:
  1a: |
    With the image plane in front of the centre of projection, $x = fX/Z$ and $y = fY/Z$.
    For $f = 10$ and $P = (3, 2, 1)$: $x = 10 \cdot 3 / 1 = 30$ and $y = 10 \cdot 2 / 1 = 20$.
    So $p = (30, 20)$.
  1b: |
    **Difference** (`inverted`): both planes lie at distance $f$ from the COP, so the similar
    triangles are the same; behind the COP $x = -fX/Z,\ y = -fY/Z$ (the image is turned by 180°),
    in front of it $x = fX/Z,\ y = fY/Z$ (upright).
    **Physical model** (`behind`): in a real pinhole camera the light passes through the hole and
    forms an inverted image on the film at the back of the box.
    **Justification** (`equivalent`): the virtual plane in front gives the same image, only upright,
    and its equations carry no minus signs.
  1c: |
    From $x = fX/Z$, $y = fY/Z$ the image coordinates are proportional to $f$ and to $1/Z$.
    **Bigger $f$** (`bigger`): the projection grows in proportion to $f$ (and the field of view narrows).
    **Bigger distance $Z$** (`smaller`): the projection shrinks in inverse proportion to $Z$.
  1d: |
    A 2D point $(x, y)$ is $(x, y, 1)$ in homogeneous coordinates, so $(1, 1) \mapsto (1, 1, 1)$.
    Homogeneous points are defined up to a nonzero scale $\lambda$: $\lambda(1, 1, 1)$ is the same
    point, e.g. $\lambda = 2$ gives $(2, 2, 2)$, since $(2/2, 2/2) = (1, 1)$.
  1e: |
    Divide by the last coordinate: $(x, y, w) \mapsto (x/w, y/w)$.
    For $(1, 1, 2)$: $(1/2, 1/2)$.
  1f: |
    **Meaning** (`point_at_infinity`): with $w = 0$ there is no Cartesian point $(x/w, y/w)$.
    $(1, 1, 0)$ is the limit of $(t, t, 1) \sim (1, 1, 1/t)$ as $t \to \infty$: the ideal point
    where all lines with direction $(1, 1)$ meet.
    **Direction**: the first two coordinates, $(1, 1)$.
  1g: |
    `up_to_scale`: homogeneous points are equal up to scale, $(x, y, w) \sim \lambda(x, y, w)$.
    So the matrix can output $(fX, fY, Z)$, i.e. $w = Z$, which is linear in $(X, Y, Z, 1)$; the
    non-linear division by $Z$ is left to the conversion $(x/w, y/w) = (fX/Z, fY/Z)$.
  1h: |
    $M$ maps a homogeneous 3D point (4 entries) to a homogeneous image point (3 entries), so $M$ is
    $3 \times 4$. $K$ is the $3 \times 3$ calibration matrix; $[I|0]$ is $3 \times 4$, made of the
    $3 \times 3$ identity $I$ and a $3 \times 1$ zero column $0$.
    Check: $(3 \times 3)(3 \times 4) = 3 \times 4$.
  1i: |
    Write $P$ homogeneously as $(1, 2, 3, 1)^T$ and multiply:
    $M(1,2,3,1)^T = (1+4+9+4,\ 5+12+21+8,\ 1+4+3+2) = (18, 46, 10)$.
    Divide by the last coordinate $10$: $p = (18/10, 46/10) = (9/5, 23/5) = (1.8, 4.6)$.
  2a: |
    $T(2,3) = \begin{bmatrix}1&0&2\\0&1&3\\0&0&1\end{bmatrix}$ applied to $(1, 1, 1)^T$ gives
    $(1+2,\ 1+3,\ 1) = (3, 4, 1)$, so the point is $(3, 4)$.
  2b: |
    $S(2,2) = \begin{bmatrix}2&0&0\\0&2&0\\0&0&1\end{bmatrix}$ applied to $(1, 1, 1)^T$ gives
    $(2 \cdot 1,\ 2 \cdot 1,\ 1) = (2, 2, 1)$, so the point is $(2, 2)$.
  2c: |
    Counter-clockwise rotation: $x' = x\cos\theta - y\sin\theta$, $y' = x\sin\theta + y\cos\theta$.
    With $\cos 45° = \sin 45° = \tfrac{\sqrt{2}}{2}$ and $(x, y) = (1, 1)$:
    $x' = \tfrac{\sqrt{2}}{2} - \tfrac{\sqrt{2}}{2} = 0$, $y' = \tfrac{\sqrt{2}}{2} + \tfrac{\sqrt{2}}{2} = \sqrt{2}$.
    So the point is $(0, \sqrt{2})$.
  2d: |
    Move the centre to the origin, rotate, move back: $T(2,2)\,R(45°)\,T(-2,-2)$ applied to $(1, 1, 1)$.
    $T(-2,-2)$: $(1, 1) \mapsto (-1, -1)$.
    $R(45°)$: $(-1, -1) \mapsto (-\tfrac{\sqrt{2}}{2} + \tfrac{\sqrt{2}}{2},\ -\tfrac{\sqrt{2}}{2} - \tfrac{\sqrt{2}}{2}) = (0, -\sqrt{2})$.
    $T(2,2)$: $(0, -\sqrt{2}) \mapsto (2, 2 - \sqrt{2}) \approx (2, 0.586)$.
  2e: |
    Matrices act on column vectors from the left, so the first transform is the rightmost factor:
    $P' = T(RP) = (TR)P$. The combined matrix is $TR$.
  2f: |
    $M = \mathrm{diag}(3, 2, 1)$ maps $(x, y, 1)$ to $(3x, 2y, 1)$.
    It is a **scaling** about the origin by $(s_x, s_y) = (3, 2)$.
  2g: |
    $M$ maps $(x, y, 1)$ to $(x + 1, y + 2, 1)$: the last column holds the shift.
    It is a **translation** by $(t_x, t_y) = (1, 2)$.
  2h: |
    The inverse of a scaling $S(s_x, s_y)$ is $S(1/s_x, 1/s_y)$, so
    $M^{-1} = \begin{bmatrix}1/3&0&0\\0&1/2&0\\0&0&1\end{bmatrix}$.
    Check: $M M^{-1} = \mathrm{diag}(3 \cdot \tfrac13,\ 2 \cdot \tfrac12,\ 1) = I$.
  2i: |
    The inverse of a product reverses its order: $(AB)^{-1} = B^{-1}A^{-1}$.
    With $R(45°)^{-1} = R(-45°)$ and $T(1,2)^{-1} = T(-1,-2)$:
    $M^{-1} = (R(45°)\,T(1,2))^{-1} = T(-1,-2)\,R(-45°)$.
  2j: |
    In 2D, $(a, b)$ is perpendicular to $(-b, a)$ (a 90° rotation).
    For $(1, 3)$: $(-3, 1)$; check $(1, 3) \cdot (-3, 1) = -3 + 3 = 0$.
    Any nonzero multiple, e.g. $(3, -1)$, is also right.
  2k: |
    $\mathrm{proj}_v u = \dfrac{u \cdot v}{v \cdot v}\, v$ with $u = (1, 3)$, $v = (2, 5)$.
    $u \cdot v = 2 + 15 = 17$, $v \cdot v = 4 + 25 = 29$.
    $\tfrac{17}{29}(2, 5) = (34/29, 85/29) \approx (1.172, 2.931)$.
  3a: |
    Two reasons apply (`pixel_units`, `world_frame`):
    - images are measured in pixels from a corner of the sensor, not in millimetres from the optical
      centre, and the $x$ and $y$ scales can differ ($k_u \ne k_v$);
    - scene points are given in a world frame in which the camera has its own position and
      orientation, a translation $T$ and a rotation $R$.
  3b: |
    $T$ is the camera's position in world coordinates, so first express $P$ relative to it: $P - T$.
    $R$ has the camera's axes as columns; the camera coordinates are the components of $P - T$
    along those axes, i.e. dot products with the columns: $P' = R^T (P - T)$ (using $R^{-1} = R^T$).
  3c: |
    The rotation of the camera with respect to the world maps the camera's unit axes to
    $\hat{x}, \hat{y}, \hat{z}$, so they are the columns of $R$:
    $R = [\hat{x}\ \hat{y}\ \hat{z}] = \begin{bmatrix}x_1&y_1&z_1\\x_2&y_2&z_2\\x_3&y_3&z_3\end{bmatrix}$.
    Indeed $R e_1 = \hat{x}$, $R e_2 = \hat{y}$, $R e_3 = \hat{z}$.
  3d: |
    From $P' = R^T(P - T) = R^T P - R^T T$:
    **$R^*$** (`inverse_rotation`) $= R^T = R^{-1}$, the rotation of the world with respect to the camera.
    **$T^*$** (`world_origin`) $= -R^T T$, the position of the world origin in camera coordinates
    (put $P = 0$).
  3e: |
    A length in mm times $k_u$ (resp. $k_v$) pixels per mm is a length in pixels, and the optical
    centre sits at $(u_0, v_0) = (512, 512)$: $u = k_u x + 512$, $v = k_v y + 512$.
    In homogeneous coordinates:
    $\begin{bmatrix}k_u&0&512\\0&k_v&512\\0&0&1\end{bmatrix}$.
  3f: |
    **Intrinsic** (`K`): $K^*$, the $3 \times 3$ upper-triangular matrix with the focal length in
    pixels ($fk_u$, $fk_v$), the optical centre $(u_0, v_0)$ and the skew; it does not change when the
    camera moves.
    **Extrinsic** (`R`, `T`): $R^*$ and $T^*$, the camera's pose (orientation and position) relative
    to the world.
  3g: |
    `axes_not_perpendicular`: the rows and columns of the sensor array may not be exactly
    perpendicular. The skew parameter (the entry $s$, or the angle $\theta$ between the pixel axes,
    in $K$) models that angle; for perpendicular axes it is $0$.
  3h: |
    **Model** (`radial_scaling`): each ideal image point is moved along the radius from the centre by
    a factor $\lambda = 1 + \kappa_1 d^2 + \kappa_2 d^4 + \dots$ of its distance $d$ from the centre.
    **Complication** (`non_linear`): the projection is no longer a linear matrix equation, so
    calibration needs a non-linear estimation instead of a linear least-squares fit.
  3i: |
    **Weak perspective** (`common_depth`): the object's depth range is small compared with its
    distance $Z_0$, so all points get the same depth $Z_0$: an orthographic projection scaled by
    $f/Z_0$.
    **Affine camera** (`linear_map`): the $3 \times 4$ matrix has last row $(0, 0, 0, 1)$, so the image
    is a linear map of the 3D point plus a 2D shift; parallel lines stay parallel.
  4a: |
    **Surface radiance** (`per_solid_angle`): power leaving a surface point in one direction, per unit
    foreshortened area per unit solid angle, in $\mathrm{W\,m^{-2}\,sr^{-1}}$.
    **Image irradiance** (`incident_per_area`): power arriving at the image plane per unit area, from
    all directions together, in $\mathrm{W\,m^{-2}}$. It is what the pixel measures.
  4b: |
    $E = L\,\dfrac{\pi}{4}\left(\dfrac{d}{f}\right)^2 \cos^4\alpha$.
    The irradiance is proportional to the radiance $L$; it grows with the aperture $d$ and falls with
    the focal length $f$ as $(d/f)^2$; and $\cos^4\alpha$ is the fall-off away from the optical axis
    (foreshortening of the aperture and of the pixel, and the longer distance, $\cos^2\alpha$).
  4c: |
    `reflected_fraction`: the albedo $\rho$ is the fraction of the incident light that the surface
    reflects, $0 \le \rho \le 1$, as in the Lambertian model $I = \rho I_0 \cos\theta$.
    It is a property of the surface alone: near 1 for white, near 0 for black.
  4d: |
    `three_cones`: the eye has three kinds of cones (long, medium and short wavelengths), so any
    spectrum is reduced to three responses and three primaries can match most colours we see.
  4e: |
    `greys`: on the diagonal $R = G = B$, so no channel dominates and there is no hue, only intensity:
    the greys, from black at $(0, 0, 0)$ to white at $(1, 1, 1)$.
  4f: |
    `colour_matching`: by colour-matching experiments, observers match each spectral colour with three
    primaries; this gives the CIE matching functions $\bar r(\lambda), \bar g(\lambda), \bar b(\lambda)$,
    and a colour's RGB values are its spectrum weighted by them (some need negative amounts).
  4g: |
    **Use** (`luminance`): $Y$ is the perceived brightness, weighted like the eye's sensitivity (most to
    green); it separates brightness from the chromaticity $x = X/(X+Y+Z)$, $y = Y/(X+Y+Z)$.
    **Value**: $Y = 0.17697R + 0.81240G + 0.01063B$, so for $(1, 0, 0)$:
    $Y = 0.17697 \cdot 1 + 0 + 0 = 0.17697$.
  4h: |
    Two advantages apply (`perceptually_uniform`, `separate_lightness`):
    - LAB is close to perceptually uniform: equal Euclidean distances are roughly equal perceived
      colour differences;
    - it separates the lightness $L$ from the two colour axes $a$ (green–red) and $b$ (blue–yellow).
