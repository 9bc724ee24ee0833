id: l12-12
title: How many points does calibration need?
topic: camera calibration
points: 2
kind: dlt_point_count
prompt: |
  A student marks $n = {{n}}$ points of a calibration object whose world coordinates are known, and
  finds their image coordinates. With the lecture's least squares ($a_{44} = 1$):

  - `equations`: how many linear equations do the {{n}} points give?
  - `unknowns`: how many unknowns are there?
  - `minimum_points`: the fewest points that can determine the camera;
  - `enough`: are {{n}} points enough? `yes` or `no`;
  - `why`: the reason (the id of one option).
params:
  n: 5
answer:
  parts:
    equations: {type: number, label: "equations from {{n}} points"}
    unknowns: {type: number, label: unknowns}
    minimum_points: {type: number, label: the minimum number of points}
    enough:
      type: choice
      label: "are {{n}} points enough?"
      options:
        - {id: "yes", text: "Yes.", feedback: "Enough only when the 2n equations reach the 11 unknowns: n ≥ 6."}
        - {id: "no", text: "No.", feedback: "Fewer than 11 equations leave a family of solutions; 2n ≥ 11 needs n ≥ 6."}
    why:
      type: choice
      label: why
      options:
        - id: underdetermined
          text: >-
            Each point gives two equations, one for x and one for y; with a44 = 1 fixing the scale,
            11 unknowns remain, so 2n ≥ 11 needs n ≥ 6.
          correct: true
          feedback: Right. Six points give 12 equations for 11 unknowns; more points give a least-squares fit.
        - id: twelve_unknowns
          text: >-
            All 12 entries are unknown and each point gives two equations, so 2n ≥ 12 needs n ≥ 6;
            with 5 points the homogeneous system has only the zero solution.
          feedback: >-
            The homogeneous system C p = 0 always has the solution 0, and any multiple of a solution
            is one: the scale is free, so only 11 unknowns count (fix a44 = 1).
        - id: one_per_point
          text: >-
            Each point gives one equation, its distance from the image centre, so the 11 unknowns
            left after a44 = 1 need at least 11 points.
          feedback: Each correspondence gives two equations, one from x and one from y.
mistakes:
  - name: scale_not_removed
    part: unknowns
    formula: "12"
    credit: 0.25
    feedback: >-
      The twelve entries are fixed only up to scale (C p = 0 is homogeneous), so one can be set:
      a44 = 1 leaves 11 unknowns.
  - name: one_equation_per_point
    part: equations
    formula: "n"
    credit: 0
    feedback: Each correspondence gives two equations, one for x and one for y.
  - name: half_a_point
    part: minimum_points
    formula: "11/2"
    credit: 0.25
    feedback: "Points come whole: 2n ≥ 11 needs n ≥ 5.5, so n = 6."
variants:
  draw:
    n: {choices: [3, 4, 5, 7, 8, 9, 10]}
