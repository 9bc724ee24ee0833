id: l12-21
title: Where was the camera?
topic: camera calibration
points: 4
kind: camera_location
prompt: |
  As in the lecture's San Francisco example, a photograph of a city was calibrated against
  landmarks of known position: $X$ east, $Y$ north, $Z$ up (feet above sea level), the origin a
  downtown landmark that is in the picture. The camera matrix (rows $a_1$, $a_2$, $a_4$, up to
  scale) is
  $$M = \begin{bmatrix} -3932 & -23012 & -1920 & -1359600 \\ -9249 & -3854 & 18420 & 2022000 \\ -12 & -5 & -2 & 13760 \end{bmatrix}.$$

  - `centre`: where did the camera stand? `[X, Y, Z]`;
  - `height`: at what height above sea level (feet)?
  - `heading`: which way did it face? The horizontal direction of the normal of the plane
    $c_{h4} = 0$, taken pointing towards the landmark, as an angle in degrees counter-clockwise
    from east, between −180 and 180;
  - `tilt`: the angle of that normal above the horizontal, in degrees (negative: looking down).

  Decimals with three significant figures are fine.
params:
  M: [[-3932, -23012, -1920, -1359600], [-9249, -3854, 18420, 2022000], [-12, -5, -2, 13760]]
  visible: [0, 0, 0]
answer:
  parts:
    centre: {type: vector, label: the camera position (feet)}
    height: {type: number, label: height above sea level (feet)}
    heading: {type: number, label: heading (degrees from east)}
    tilt: {type: number, label: tilt (degrees)}
mistakes:
  - name: normal_taken_backwards
    part: heading
    formula: "180*atan(5/12)/pi"
    credit: 0.25
    feedback: >-
      (a41, a42, a43) is only known up to sign. Take the sign that points at the scene: the
      landmark at the origin is in front of the camera, a41·0 + a42·0 + a43·0 + a44 > 0, so the
      normal as given points towards it.
  - name: tilt_sign
    part: tilt
    formula: "180*atan(2/13)/pi"
    credit: 0.25
    feedback: >-
      The camera looks down at the city (the normal's Z component is negative), so the tilt is
      negative.
  - name: centre_given_as_last_column
    part: centre
    formula: ["a14/a44", "a24/a44", "1"]
    credit: 0
    feedback: The camera centre is the null space of M, the point with M (X, Y, Z, 1) = 0.
variants: {fixed: true}  # the lecture's "where was the camera" matrix (its San Francisco example), and its mistakes are its own angles
