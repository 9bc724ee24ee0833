id: 4c
title: The albedo of a surface
topic: color and photometric image formation
points: 1
kind: conceptual
prompt: |
  Define the albedo of a surface.

  Answer with the id of one option.
answer:
  type: choice
  options:
    - id: reflected_fraction
      text: >-
        The fraction of the incident light that the surface reflects, between 0 and 1 (ρ in I =
        ρ I₀ cos θ).
      correct: true
      feedback: >-
        Right. Albedo is the ratio of reflected to received irradiance, a property of the surface
        alone: 1 for a perfect white reflector, near 0 for a black one.
    - id: image_brightness
      text: The brightness of the surface as it appears in the image.
      feedback: >-
        Image brightness also depends on the light source, the angle θ between the light and the
        surface normal and the camera. Albedo is the surface's own share of light it reflects.
    - id: absorbed_fraction
      text: The fraction of the incident light that the surface absorbs.
      feedback: >-
        The absorbed fraction is 1 minus the albedo. Albedo is the fraction that is reflected.
    - id: radiance
      text: The radiance that the surface emits, measured in W·m⁻²·sr⁻¹.
      feedback: >-
        Albedo has no unit: it is a ratio, reflected over incident light, between 0 and 1.
    - id: shininess
      text: >-
        How shiny the surface is: the share of its reflection that goes into the mirror
        direction rather than being spread out.
      feedback: >-
        Shininess is specularity, a different property. Albedo is the total fraction of light
        reflected, for a matte (Lambertian) surface the same in all directions.
