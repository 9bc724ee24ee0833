id: l12-21
title: Where was the camera?
topic: camera calibration
points: 4
kind: camera_location
prompt: |
  As in the lecture's San Francisco example, a 1920 × 1080 pixel photograph of a city was
  calibrated against landmarks of known position: $X$ east, $Y$ north, $Z$ up (feet above sea
  level), the origin a downtown landmark that is in the picture. The camera matrix (rows $a_1$,
  $a_2$, $a_4$, up to scale) is
  $$M = \begin{bmatrix} -768900 & 4482000 & -349440 & 2417539200 \\ -759600 & 316500 & -3999060 & 2726065800 \\ -2340 & 975 & -364 & 3257020 \end{bmatrix}.$$

  - `centre`: where did the camera stand? `[X, Y, Z]`;
  - `height`: at what height above sea level (feet)?
  - `heading`: which way did it face? The horizontal direction of the normal of the plane
    $c_{h4} = 0$, with the sign that points the way the camera looks (to the landmark's side of
    the plane), as an angle in degrees counter-clockwise from east, between −180 and 180;
  - `tilt`: the angle of that normal above the horizontal, in degrees (negative: looking down).

  Decimals with three significant figures are fine.
params:
  # a camera of the lecture's form, f_x = f_y = 1500 px and (o_x, o_y) = (960, 540) (the middle of
  # the frame), at (1200, -300, 430) looking along (-180, 75, -28)/197 with no roll; the landmark at
  # the origin is imaged at (742.3, 837.0), inside the frame
  M: [[-768900, 4482000, -349440, 2417539200], [-759600, 316500, -3999060, 2726065800], [-2340, 975, -364, 3257020]]
  visible: [0, 0, 0]
answer:
  parts:
    centre: {type: vector, label: the camera position (feet)}
    height: {type: number, label: height above sea level (feet)}
    heading: {type: number, unit: degrees, label: heading (degrees from east)}
    tilt: {type: number, unit: degrees, label: tilt (degrees)}
mistakes:
  - name: normal_taken_backwards
    part: heading
    formula: "-180*atan(5/12)/pi"
    credit: 0.25
    feedback: >-
      (a41, a42, a43) is only known up to sign. Take the sign that points at the scene: the
      landmark at the origin is in front of the camera, a41·0 + a42·0 + a43·0 + a44 > 0, so the
      normal as given points towards it.
  - name: tilt_sign
    part: tilt
    formula: "180*atan(28/195)/pi"
    credit: 0.25
    feedback: >-
      The camera looks down at the city (the normal's Z component is negative), so the tilt is
      negative.
  - name: centre_given_as_last_column
    part: centre
    formula: ["a14/a44", "a24/a44", "1"]
    credit: 0
    feedback: The camera centre is the null space of M, the point with M (X, Y, Z, 1) = 0.
variants: {fixed: true}  # after the lecture's San Francisco camera (430 ft up, about 8° down); its mistakes are its own angles
