id: w1c
title: Points at infinity
topic: homogeneous coordinates
points: 1
kind: conceptual
prompt: |
  Which homogeneous coordinates describe a point at infinity of the plane?
answer:
  type: choice
  options:
    - id: w_one
      text: Those whose last coordinate is 1.
      feedback: A last coordinate of 1 is an ordinary point, written in its usual form.
    - id: w_zero
      text: Those whose last coordinate is 0.
      correct: true
      feedback: Right. Dividing by w = 0 is impossible, so the point has no cartesian form.
    - id: all_zero
      text: Every coordinate 0.
      feedback: The zero vector is not a homogeneous point at all.
