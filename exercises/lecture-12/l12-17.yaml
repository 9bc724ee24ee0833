id: l12-17
title: Where is the camera, given its pose?
topic: camera calibration
points: 2
kind: camera_centre_from_pose
prompt: |
  A camera's extrinsic parameters map world to camera coordinates by $P_c = R\,P_w + T$ with
  $R = {{R}}$ and
  $T = {{T}}$ (mm). Where is the camera's centre in world coordinates? Write it as
  `[X, Y, Z]`.
params:
  R: [["2/3", "-1/3", "2/3"], ["2/3", "2/3", "-1/3"], ["-1/3", "2/3", "2/3"]]
  T: [30, -60, 900]
answer:
  type: vector
mistakes:
  - name: centre_given_as_translation
    formula: [T1, T2, T3]
    credit: 0
    feedback: >-
      T is the world origin in camera coordinates, not the camera in world coordinates. The
      centre is the point with P_c = 0: R C + T = 0, so C = −Rᵀ T.
  - name: rotation_not_undone
    formula: ["-T1", "-T2", "-T3"]
    credit: 0.25
    feedback: >-
      −T would be the centre only if R were the identity. Undo the rotation too: C = −Rᵀ T.
  - name: transposed_rotation
    params: {R: [[R11, R21, R31], [R12, R22, R32], [R13, R23, R33]]}   # Rᵀ in place of R
    credit: 0.25
    feedback: >-
      You multiplied by R where its inverse is needed: C = −R⁻¹ T, and for a rotation R⁻¹ = Rᵀ
      (you computed −R T).
variants:
  draw:
    # exact rotations with entries in thirds, none symmetric (a half turn has R = Rᵀ, hiding transposed_rotation)
    R: {choices: [[["2/3", "-1/3", "2/3"], ["2/3", "2/3", "-1/3"], ["-1/3", "2/3", "2/3"]],
                  [["2/3", "2/3", "-1/3"], ["-1/3", "2/3", "2/3"], ["2/3", "-1/3", "2/3"]],
                  [["2/3", "-2/3", "-1/3"], ["2/3", "1/3", "2/3"], ["-1/3", "-2/3", "2/3"]],
                  [["1/3", "2/3", "2/3"], ["-2/3", "2/3", "-1/3"], ["-2/3", "-1/3", "2/3"]]]}
    T: {entries: [{range: [-90, 90], step: 30, exclude: [0]}, {range: [-90, 90], step: 30, exclude: [0]},
                  {range: [300, 1200], step: 30}]}   # multiples of 30, so C = −Rᵀ T is whole millimetres
  constraints:
    # T off the rotation axis, (R − Rᵀ) T ≠ 0: on it Rᵀ T = R T = T, and rotation_not_undone and
    # transposed_rotation would both give the right centre
    - positive: "((R12 - R21)*T2 + (R13 - R31)*T3)^2 + ((R21 - R12)*T1 + (R23 - R32)*T3)^2 + ((R31 - R13)*T1 + (R32 - R23)*T2)^2"
