student: answer-key
answers:
  pe-01: [720, -160]
  pe-02: [-1, 3, -5]
  pe-03: {homogeneous: [7, 10, 3], point: [7/3, 10/3]}
  pe-04: [2, 3, -6]
  pe-05: [1, 1/2]
  pe-06: [[16, -11, 11], [-2, 7, 11], [-2, -5, 11]]
  pe-07: [0, 1, 500/sqrt(3) - 240]
  pe-08: 2
  pe-09:
    direction: [1, 1, 2]
    vanishing_point: ["(8100 + 3000*sqrt(3))/11", "(3400 + 2400*sqrt(3))/11"]
explanations:
  pe-01: >-
    A point of the line through A with direction d is A + t d, in homogeneous coordinates
    (A + t d, 1) ~ (A/t + d, 1/t). As t grows it tends to the point at infinity (d, 0), whose image
    is K d = (800·1 + 320·2, 800·(−1) + 240·2, 2) = (1440, −320, 2), i.e. (720, −160). The base point
    A drops out: every line of the family has the same vanishing point.
  pe-02: >-
    A point (x, y) lies on l = (a, b, c) when l · (x, y, 1) = 0, so the line through p and q is
    perpendicular to both p̃ = (1, 2, 1) and q̃ = (4, 3, 1): l = p̃ × q̃ = (2·1 − 1·3, 1·4 − 1·1,
    1·3 − 2·4) = (−1, 3, −5). Check: −1 + 6 − 5 = 0 at p and −4 + 9 − 5 = 0 at q.
  pe-03: >-
    Dually, the point on both lines is perpendicular to both: x = l × m = ((−1)(−8) − 1·1,
    1·2 − 1·(−8), 1·1 − (−1)·2) = (7, 10, 3). Dividing by the last coordinate gives the cartesian
    point (7/3, 10/3); check: 7/3 − 10/3 + 1 = 0 and 14/3 + 10/3 − 8 = 0.
  pe-04: >-
    Project two points of the line: a = P (1, 0, 2, 1) = (6, 2, 3) and b = P (0, 1, 4, 1) = (6, 6, 5).
    The image of the line is the line through them, a × b = (2·5 − 3·6, 3·6 − 6·5, 6·6 − 2·6) =
    (−8, −12, 24), which is (2, 3, −6) up to scale. Check: 2·6 + 3·2 − 6·3 = 0.
  pe-05: >-
    In homogeneous coordinates H (2, 1, 1) = (1·2 + 2·1 + 0, 0 + 1 + 1, 2 + 0 + 2) = (4, 2, 4);
    dividing by w = 4 gives the image point (1, 1/2).
  pe-06: >-
    The eight DLT equations, two per corner, have a one-dimensional null space; scaled so that
    h33 = 1 it is H = [[16/11, −1, 1], [−2/11, 7/11, 1], [−2/11, −5/11, 1]], here written times 11.
    The corners check it: (0, 0) ↦ (1, 1)/1 = (1, 1); (1, 0) ↦ (27, 9, 9)/11 ~ (3, 1);
    (1, 1) ↦ (16, 8, 2)/11 ~ (4, 4) after dividing by w; (0, 1) ↦ (0, 18, 6)/11 ~ (0, 3).
  pe-07: >-
    A ground direction d (d · n = 0) has the vanishing point v = K R d. The line l = K⁻ᵀ R n passes
    through all of them, because lᵀ v = nᵀ Rᵀ K⁻¹ K R d = n · d = 0. With R n = (0, cos 30°, sin 30°)
    and K⁻ᵀ, l = (0, √3/1000, 1/2 − 6√3/25), which times 1000/√3 is (0, 1, 500/√3 − 240): the
    horizontal line y = 240 − 500 tan 30° ≈ −48.7, above the top of the image.
  pe-08: >-
    Normalise the line so that its normal (a, b) has length 1: √(3² + 4²) = 5. The signed distance
    of p is then (3·4 + 4·2 − 10)/5 = 10/5 = 2, and the distance its absolute value, 2 pixels.
  pe-09: >-
    The direction is B − A = (1, 1, 2). Its vanishing point is the image of the point at infinity
    (d, 0): P (d, 0) = K R d, where the translation t drops out. With R the rotation by 30° about y,
    R d = (cos 30° + 2 sin 30°, 1, −sin 30° + 2 cos 30°) = (√3/2 + 1, 1, √3 − 1/2), so
    K R d = (600(√3/2 + 1) + 300(√3 − 1/2), 600 + 200(√3 − 1/2), √3 − 1/2) and dividing by the last
    entry gives ((8100 + 3000√3)/11, (3400 + 2400√3)/11) ≈ (1208.7, 687.0).
