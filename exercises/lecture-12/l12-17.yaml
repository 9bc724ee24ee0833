id: l12-17
title: Where is the camera, given its pose?
topic: camera calibration
points: 2
kind: camera_centre_from_pose
prompt: |
  A camera's extrinsic parameters map world to camera coordinates by $P_c = R\,P_w + T$ with
  $R = \frac{1}{3}\begin{bmatrix} 2 & -1 & 2 \\ 2 & 2 & -1 \\ -1 & 2 & 2 \end{bmatrix}$ and
  $T = (30, -60, 900)$ (mm). Where is the camera's centre in world coordinates? Write it as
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
    params: {R: [["2/3", "2/3", "-1/3"], ["-1/3", "2/3", "2/3"], ["2/3", "-1/3", "2/3"]]}
    credit: 0.25
    feedback: >-
      You multiplied by R where its inverse is needed: C = −R⁻¹ T, and for a rotation R⁻¹ = Rᵀ
      (you computed −R T).
