id: 4a
title: Surface radiance and image irradiance
topic: color and photometric image formation
points: 2
kind: conceptual
prompt: |
  Explain the difference between surface radiance and image irradiance.

  Answer each part with the id of one option.
answer:
  parts:
    radiance:
      type: choice
      label: Surface radiance
      options:
        - id: per_solid_angle
          text: >-
            The power leaving a surface point in one direction, per unit foreshortened area per
            unit solid angle (W·m⁻²·sr⁻¹).
          correct: true
          feedback: >-
            Right. Radiance describes the light the scene sends out and depends on the direction;
            the camera samples it along the ray from the surface point to the lens.
        - id: per_area
          text: >-
            The total power leaving the surface per unit area, over all directions together,
            measured in watts per square metre (W·m⁻²).
          feedback: >-
            That is the exitance (radiosity). Radiance is also per unit solid angle, in
            W·m⁻²·sr⁻¹: it measures the light going out in one direction.
        - id: at_image
          text: The power of the light arriving at the image plane, per unit area.
          feedback: >-
            That is the image irradiance. Radiance is a property of the scene: the light leaving
            a surface point, per unit area and solid angle.
        - id: reflectance
          text: The fraction of the incoming light that the surface sends back out.
          feedback: >-
            That ratio is the surface's reflectance (its albedo), a number without units.
            Radiance is an amount of light, in W·m⁻²·sr⁻¹.
    irradiance:
      type: choice
      label: Image irradiance
      options:
        - id: incident_per_area
          text: >-
            The power arriving at the image plane per unit area, from all directions together
            (W·m⁻²).
          correct: true
          feedback: >-
            Right. Irradiance is incoming light on the sensor; it is what the pixel measures, and
            it is proportional to the scene radiance, E = L (π/4)(d/f)² cos⁴α.
        - id: per_solid_angle
          text: >-
            The power arriving at the image plane per unit area and per unit solid angle
            (W·m⁻²·sr⁻¹).
          feedback: >-
            Irradiance is summed over all incoming directions, so its unit is W·m⁻² with no
            steradian. Per unit solid angle is radiance.
        - id: leaving_surface
          text: The light that the scene surface emits or reflects towards the camera.
          feedback: >-
            That is the surface radiance. Irradiance is the light arriving at a surface, here the
            image plane, per unit area.
        - id: same_quantity
          text: >-
            The same quantity as the surface radiance, only measured at the camera's image plane
            rather than at the surface.
          feedback: >-
            They are different quantities with different units (W·m⁻² against W·m⁻²·sr⁻¹); the
            radiometry equation E = L (π/4)(d/f)² cos⁴α relates them.
