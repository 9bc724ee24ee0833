id: l12-16
title: The camera the noisy checkerboard recovers
topic: camera calibration
points: 4
kind: calibrate_and_decompose
prompt: |
  The calibration rig is an L of two checkerboards with 40 mm squares: 30 corners on the
  floor ($Z = 0$) and 30 on the wall ($X = 0$), so the points are not coplanar. A camera
  photographs it; each image coordinate (in pixels) is measured with Gaussian noise of standard
  deviation $\sigma = 0.5$ px (the data were made by
  `examples/lecture-12/make_calibration_data.py`, seed 20121029). World points in mm:

  ```
  #   world (X, Y, Z)  ->  image (x, y)
   1  (40, 40, 0)  ->  (325.91, 239.00)
   2  (80, 40, 0)  ->  (357.22, 221.80)
   3  (120, 40, 0)  ->  (392.28, 203.01)
   4  (160, 40, 0)  ->  (429.98, 182.77)
   5  (200, 40, 0)  ->  (470.24, 160.47)
   6  (240, 40, 0)  ->  (514.50, 135.74)
   7  (40, 80, 0)  ->  (289.98, 223.29)
   8  (80, 80, 0)  ->  (321.98, 204.61)
   9  (120, 80, 0)  ->  (356.85, 183.81)
  10  (160, 80, 0)  ->  (394.87, 162.15)
  11  (200, 80, 0)  ->  (434.65, 138.51)
  12  (240, 80, 0)  ->  (480.16, 112.01)
  13  (40, 120, 0)  ->  (252.97, 205.14)
  14  (80, 120, 0)  ->  (283.86, 185.43)
  15  (120, 120, 0)  ->  (319.09, 163.82)
  16  (160, 120, 0)  ->  (357.79, 140.34)
  17  (200, 120, 0)  ->  (397.09, 115.15)
  18  (240, 120, 0)  ->  (441.98, 85.85)
  19  (40, 160, 0)  ->  (212.84, 186.54)
  20  (80, 160, 0)  ->  (244.75, 165.48)
  21  (120, 160, 0)  ->  (278.33, 141.83)
  22  (160, 160, 0)  ->  (316.19, 115.77)
  23  (200, 160, 0)  ->  (356.18, 88.80)
  24  (240, 160, 0)  ->  (401.31, 58.47)
  25  (40, 200, 0)  ->  (170.07, 168.07)
  26  (80, 200, 0)  ->  (200.61, 144.31)
  27  (120, 200, 0)  ->  (233.37, 118.23)
  28  (160, 200, 0)  ->  (271.12, 90.88)
  29  (200, 200, 0)  ->  (311.56, 60.39)
  30  (240, 200, 0)  ->  (355.32, 26.14)
  31  (0, 40, 40)  ->  (294.55, 294.16)
  32  (0, 80, 40)  ->  (259.10, 279.45)
  33  (0, 120, 40)  ->  (221.19, 265.26)
  34  (0, 160, 40)  ->  (179.54, 248.20)
  35  (0, 200, 40)  ->  (136.22, 231.37)
  36  (0, 240, 40)  ->  (88.99, 212.60)
  37  (0, 40, 80)  ->  (294.45, 333.93)
  38  (0, 80, 80)  ->  (256.56, 322.51)
  39  (0, 120, 80)  ->  (217.68, 307.69)
  40  (0, 160, 80)  ->  (174.86, 292.24)
  41  (0, 200, 80)  ->  (128.59, 276.76)
  42  (0, 240, 80)  ->  (80.66, 259.28)
  43  (0, 40, 120)  ->  (292.12, 378.24)
  44  (0, 80, 120)  ->  (254.32, 365.65)
  45  (0, 120, 120)  ->  (215.13, 352.39)
  46  (0, 160, 120)  ->  (170.54, 338.98)
  47  (0, 200, 120)  ->  (123.01, 324.60)
  48  (0, 240, 120)  ->  (71.24, 308.39)
  49  (0, 40, 160)  ->  (291.46, 422.92)
  50  (0, 80, 160)  ->  (252.29, 412.96)
  51  (0, 120, 160)  ->  (210.62, 401.90)
  52  (0, 160, 160)  ->  (164.19, 389.21)
  53  (0, 200, 160)  ->  (116.08, 375.25)
  54  (0, 240, 160)  ->  (62.39, 360.89)
  55  (0, 40, 200)  ->  (291.47, 472.47)
  56  (0, 80, 200)  ->  (250.61, 463.29)
  57  (0, 120, 200)  ->  (206.41, 454.39)
  58  (0, 160, 200)  ->  (159.30, 444.28)
  59  (0, 200, 200)  ->  (107.83, 432.07)
  60  (0, 240, 200)  ->  (51.94, 419.07)
  ```

  Calibrate the camera (least squares with $a_{44} = 1$, as in l12-15), then decompose the
  matrix as in the lecture (the world origin is in front of the camera) and give

  - `f_x`, `f_y`: the focal lengths in pixels, $f/s_x$ and $f/s_y$;
  - `o_x`, `o_y`: the image centre in pixels;
  - `centre`: where the camera is, in world coordinates (mm): as in the lecture, the null space of
    the calibrated $M$, the point with $M\,(X, Y, Z, 1)^T = 0$ where every back-projected ray meets.

  The lecture's form: $x_{im} = -f_x\,(r_1 \cdot P + T_x)/(r_3 \cdot P + T_z) + o_x$, and the
  same for $y$ with $f_y$, $r_2$, $T_y$, $o_y$. The noise limits what the data can tell: any
  answer within three standard deviations of the estimate under this noise is accepted
  (15 px for $f_x$ and $f_y$, 11 px for $o_x$, 12 px for $o_y$, 7.6 mm for each coordinate of
  the centre).
params:
  world:
    - [40, 40, 0]
    - [80, 40, 0]
    - [120, 40, 0]
    - [160, 40, 0]
    - [200, 40, 0]
    - [240, 40, 0]
    - [40, 80, 0]
    - [80, 80, 0]
    - [120, 80, 0]
    - [160, 80, 0]
    - [200, 80, 0]
    - [240, 80, 0]
    - [40, 120, 0]
    - [80, 120, 0]
    - [120, 120, 0]
    - [160, 120, 0]
    - [200, 120, 0]
    - [240, 120, 0]
    - [40, 160, 0]
    - [80, 160, 0]
    - [120, 160, 0]
    - [160, 160, 0]
    - [200, 160, 0]
    - [240, 160, 0]
    - [40, 200, 0]
    - [80, 200, 0]
    - [120, 200, 0]
    - [160, 200, 0]
    - [200, 200, 0]
    - [240, 200, 0]
    - [0, 40, 40]
    - [0, 80, 40]
    - [0, 120, 40]
    - [0, 160, 40]
    - [0, 200, 40]
    - [0, 240, 40]
    - [0, 40, 80]
    - [0, 80, 80]
    - [0, 120, 80]
    - [0, 160, 80]
    - [0, 200, 80]
    - [0, 240, 80]
    - [0, 40, 120]
    - [0, 80, 120]
    - [0, 120, 120]
    - [0, 160, 120]
    - [0, 200, 120]
    - [0, 240, 120]
    - [0, 40, 160]
    - [0, 80, 160]
    - [0, 120, 160]
    - [0, 160, 160]
    - [0, 200, 160]
    - [0, 240, 160]
    - [0, 40, 200]
    - [0, 80, 200]
    - [0, 120, 200]
    - [0, 160, 200]
    - [0, 200, 200]
    - [0, 240, 200]
  image:
    - [325.91, 239.00]
    - [357.22, 221.80]
    - [392.28, 203.01]
    - [429.98, 182.77]
    - [470.24, 160.47]
    - [514.50, 135.74]
    - [289.98, 223.29]
    - [321.98, 204.61]
    - [356.85, 183.81]
    - [394.87, 162.15]
    - [434.65, 138.51]
    - [480.16, 112.01]
    - [252.97, 205.14]
    - [283.86, 185.43]
    - [319.09, 163.82]
    - [357.79, 140.34]
    - [397.09, 115.15]
    - [441.98, 85.85]
    - [212.84, 186.54]
    - [244.75, 165.48]
    - [278.33, 141.83]
    - [316.19, 115.77]
    - [356.18, 88.80]
    - [401.31, 58.47]
    - [170.07, 168.07]
    - [200.61, 144.31]
    - [233.37, 118.23]
    - [271.12, 90.88]
    - [311.56, 60.39]
    - [355.32, 26.14]
    - [294.55, 294.16]
    - [259.10, 279.45]
    - [221.19, 265.26]
    - [179.54, 248.20]
    - [136.22, 231.37]
    - [88.99, 212.60]
    - [294.45, 333.93]
    - [256.56, 322.51]
    - [217.68, 307.69]
    - [174.86, 292.24]
    - [128.59, 276.76]
    - [80.66, 259.28]
    - [292.12, 378.24]
    - [254.32, 365.65]
    - [215.13, 352.39]
    - [170.54, 338.98]
    - [123.01, 324.60]
    - [71.24, 308.39]
    - [291.46, 422.92]
    - [252.29, 412.96]
    - [210.62, 401.90]
    - [164.19, 389.21]
    - [116.08, 375.25]
    - [62.39, 360.89]
    - [291.47, 472.47]
    - [250.61, 463.29]
    - [206.41, 454.39]
    - [159.30, 444.28]
    - [107.83, 432.07]
    - [51.94, 419.07]
  origin: front
answer:
  parts:
    f_x: {type: number, label: f_x (pixels), tolerance: {absolute: 15}}
    f_y: {type: number, label: f_y (pixels), tolerance: {absolute: 15}}
    o_x: {type: number, label: o_x (pixels), tolerance: {absolute: 11}}
    o_y: {type: number, label: o_y (pixels), tolerance: {absolute: 12}}
    centre: {type: vector, label: the camera centre (mm), tolerance: {absolute: 7.6}}
mistakes:
  - name: centre_given_as_translation
    part: centre
    formula: [T_x, T_y, T_z]
    credit: 0
    feedback: >-
      (T_x, T_y, T_z) is where the world origin is in camera coordinates (P_c = R P_w + T), not
      where the camera is in the world. The centre is the null space of M, the point with
      M (X, Y, Z, 1)ᵀ = 0 (for an exact rotation R that is C = −Rᵀ T).
  - name: o_x_before_normalising
    part: o_x
    formula: "o_x*scale^2"
    credit: 0.25
    feedback: >-
      o_x = q1·q3 holds only after M is divided by ‖(m31, m32, m33)‖, so that q3 is a unit vector.
      With a44 = 1 the rows are far from that scale.
  - name: f_x_without_o_x
    part: f_x
    formula: "sqrt(f_x^2 + o_x^2)"
    credit: 0.25
    feedback: >-
      q1·q1 = f_x² + o_x², so f_x = sqrt(q1·q1 − o_x²): subtract o_x² before taking the root.
variants: {fixed: true}  # generated data (the same noisy checkerboard as l12-15), tolerances set by its noise
