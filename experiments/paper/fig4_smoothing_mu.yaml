# Paper Fig 4: point smoothing of one noisy subsection at five values of mu
# (convex form), solved three ways: exactly (the linear system of the
# constrained problem), by the quadratic penalty and by the augmented
# Lagrangian on the centroid-spread constraint. Higher mu keeps the points
# closer to the input. One subsection, as in the paper: 28 points of a noisy
# arc (fewer than max_points = 30, so no soft break), and HBP thresholds
# raised so that the noise makes no hard break: a corner needs a turn above
# 1.2 rad (the noise turns the polyline by at most about 0.1 rad), and no
# segment counts as a long line or as uneven.
name: fig4_smoothing_mu
description: one noisy subsection smoothed at five mu by the exact, penalty and AL solvers
stage: smooth
datasets:
  - name: noisy_arc
    generator: circle
    seed: 4
    params: {radius_mm: 10, angle_rad: 1.6, points: 28, noise_mm: 0.03}
options:
  method: paper
  preprocess:
    hbp: {abs_angle_rad: 1.2, parallel_angle_rad: 1.0, long_line_mm: 1000, uneven_ratio: 1000}
    smoothing: {form: convex}
    subsections: {min_points: 10, max_points: 30}
sweep:
  axes:
    preprocess.smoothing.method: [exact, penalty, augmented_lagrangian]
    preprocess.smoothing.mu: [0.05, 0.2, 0.5, 0.8, 0.95]
figures: [smoothing]
