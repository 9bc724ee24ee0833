# Your answers to Assignment 1: fill in each id (cvgrade sheet --student ID shows the questions).
# No student: line is needed: GitHub Classroom names this repository after your account,
# and that is who you are graded as. Every push grades this file; see the Actions tab.
answers:
  "1a":   # a vector, e.g. [3, 4]
  "1b":
    difference:   # one of: inverted, size, linear, mirrored
    physical:   # one of: behind, front, both, neither
    justification:   # one of: equivalent, negative_values, lens, homogeneous
  "1c":
    focal_length:   # one of: bigger, smaller, unchanged
    distance:   # one of: smaller, bigger, unchanged
  "1d":
    homogeneous:   # homogeneous coordinates, e.g. [2, 4, 2]
    another:   # homogeneous coordinates, e.g. [2, 4, 2]
  "1e":   # a vector, e.g. [3, 4]
  "1f":
    meaning:   # one of: point_at_infinity, finite_point, origin, undefined, direction_vector
    direction:   # a direction, e.g. [-3, 1]
  "1g":   # one of: up_to_scale, plane_w1, appended_one, distant_objects
  "1h":
    M:   # rows x columns, e.g. 3x4
    K:   # rows x columns, e.g. 3x4
    I:   # rows x columns, e.g. 3x4
    "0":   # rows x columns, e.g. 3x4
  "1i":   # a vector, e.g. [3, 4]
  "2a":   # a vector, e.g. [3, 4]
  "2b":   # a vector, e.g. [3, 4]
  "2c":   # a vector, e.g. [3, 4]
  "2d":   # a vector, e.g. [3, 4]
  "2e":   # a product such as T(1, 2) R(45)
  "2f":
    transform:   # one of: translation, scaling, rotation, rigid, identity, affine, projective
    parameters:   # a vector, e.g. [3, 4]
  "2g":
    transform:   # one of: translation, scaling, rotation, rigid, identity, affine, projective
    parameters:   # a vector, e.g. [3, 4]
  "2h":   # a list of rows, e.g. [[1, 0], [0, 1]]
  "2i":   # a product such as T(1, 2) R(45)
  "2j":   # a direction, e.g. [-3, 1]
  "2k":   # a vector, e.g. [3, 4]
  "3a":   # a list of the option ids that apply: world_frame, pixel_units, remove_division, lens_distortion, back_and_forth
  "3b":   # a product such as T(1, 2) R(45)
  "3c":   # a list of rows, e.g. [[1, 0], [0, 1]]
  "3d":
    R_star:   # one of: inverse_rotation, camera_rotation, intrinsic, any_matrix
    T_star:   # one of: world_origin, camera_position, minus_T, principal_point
  "3e":   # a list of rows, e.g. [[1, 0], [0, 1]]
  "3f":
    intrinsic:   # a list of the option ids that apply: K, R, T
    extrinsic:   # a list of the option ids that apply: K, R, T
  "3g":   # one of: axes_not_perpendicular, rectangular_pixels, rotated_camera, curved_lines
  "3h":
    model:   # one of: radial_scaling, constant_matrix, focal_length, skew
    complication:   # one of: non_linear, no_reconstruction, depth_lost, centre_unknown
  "3i":
    weak_perspective:   # one of: common_depth, orthographic, close_objects, short_focal
    affine:   # one of: linear_map, pinhole_exact, same_as_weak, vanishing_points
  "4a":
    radiance:   # one of: per_solid_angle, per_area, at_image, reflectance
    irradiance:   # one of: incident_per_area, per_solid_angle, leaving_surface, same_quantity
  "4b":   # an expression, e.g. L*pi/4
  "4c":   # one of: reflected_fraction, image_brightness, absorbed_fraction, radiance, shininess
  "4d":   # one of: three_cones, three_wavelengths, every_colour, uniform
  "4e":   # one of: greys, all_hues, secondaries, reds
  "4f":   # one of: colour_matching, always_positive, single_wavelength, sensor_values
  "4g":
    use:   # one of: luminance, green_channel, yellow, chromaticity, positivity_only
    Y:   # a number, e.g. 0.177 or 34/29
  "4h":   # a list of the option ids that apply: perceptually_uniform, separate_lightness, fewer_bits, native_hardware, linear_mixing
