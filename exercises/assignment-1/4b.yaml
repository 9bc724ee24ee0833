id: 4b
title: The radiometry equation
topic: color and photometric image formation
points: 2
kind: radiometry
prompt: |
  Write the radiometry equation relating surface radiance and image irradiance.

  Write the image irradiance $E$ as an expression in the scene radiance `L`, the lens diameter
  `d`, the focal length `f` and the angle `alpha` (or `α`) between the optical axis and the ray.
symbols:
  L: []
  d: []
  f: []
  alpha: [a]
params:
  L: L
  d: d
  f: f
  alpha: alpha
answer:
  type: expression
mistakes:
  - name: cosine_squared
    formula: "L*pi/4*(d/f)^2*cos(alpha)^2"
    credit: 0.5
    feedback: >-
      The fall-off is cos⁴α, not cos²α: one cos α for the foreshortening of the lens aperture,
      one for the pixel's area, and cos²α for the longer distance to the lens.
  - name: ratio_inverted
    formula: "L*pi/4*(f/d)^2*cos(alpha)^4"
    credit: 0.5
    feedback: >-
      A wider aperture d gathers more light and a longer focal length f spreads it over a larger
      image: E grows with (d/f)², not (f/d)².
variants:
  fixed: true   # symbols, no numbers
