# The key of week 1, in the format a student submits; cvgrade check grades it for full marks.
answers:
  w1a: [4, -2]
  w1b: [4, 1]
  w1c: w_zero
  w1d: rotation
  w1e: inverted
explanations:
  w1a: x = fX/Z = 4·2/2 = 4 and y = fY/Z = 4·(-1)/2 = -2.
  w1b: (1 + 3, 2 - 1) = (4, 1).
  w1c: A point (x, y, 0) cannot be divided by its last coordinate; it is a direction.
  w1d: A product of transforms acts on a point from right to left.
  w1e: The rays cross at the pinhole, so the image is turned upside down (both axes flip).
