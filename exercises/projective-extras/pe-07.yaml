id: pe-07
title: The horizon of the ground plane
topic: projective geometry
points: 3
kind: formula
prompt: |
  A camera with intrinsic matrix $K = {{K}}$ is tilted by ${{theta}}°$ about its $x$ axis: a world
  direction $d$ has camera coordinates $R d$, where $R$ is the rotation by ${{theta}}°$ about $x$.
  The ground is a plane whose normal, in world coordinates, is $n = {{n}}$.

  Find the horizon: the image line on which the vanishing points of all directions in the ground
  plane lie, in homogeneous coordinates $l = (a, b, c)$. Any nonzero multiple is the same line.
declare:
  K: {type: matrix 3x3, doc: the camera's intrinsic matrix}
  theta: {type: angle, doc: the tilt about the camera's x axis, in degrees}
  n: {type: vector 3, doc: the ground plane's normal in world coordinates}
params:
  K: [[500, 0, 320], [0, 500, 240], [0, 0, 1]]
  theta: 30
  n: [0, 1, 0]
where:
  tilt: linear(Rx(theta))
answer:
  type: homogeneous
  formula: inv(K)^T tilt n
mistakes:
  - name: vanishing_point_of_the_normal
    formula: K tilt n
    credit: 0
    feedback: >-
      K R n is the vanishing point of the normal direction (where vertical lines meet), a point,
      not the horizon. Lines map by the inverse transpose: a vanishing point v = K R d lies on
      l = K⁻ᵀ R n exactly when d is perpendicular to n.
  - name: forgot_the_transpose
    formula: inv(K) tilt n
    credit: 0.25
    feedback: >-
      Close: lines transform by the inverse transpose of the point map, K⁻ᵀ, not by K⁻¹. Check
      with a vanishing point v = K R d of a ground direction: lᵀ v must be 0.
  - name: rotated_the_wrong_way
    formula: inv(K)^T tilt^T n
    credit: 0.25
    feedback: >-
      You rotated the normal by Rᵀ, the camera-to-world rotation. The normal is given in world
      coordinates, so its camera coordinates are R n.
variants:
  draw:
    K: {rows: [[{range: [400, 900], step: 50}, 0, 320], [0, {range: [400, 900], step: 50}, 240], [0, 0, 1]]}
    theta: {choices: [15, 20, 30, 45, 60]}
