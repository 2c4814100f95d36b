# Paper Fig 5: one noisy subsection fitted with and without point smoothing,
# by the project's Ceres fitter and by each OCC baseline, in both pipelines
# (the paper's and the span default; the span method fits the G01 points
# themselves, so smoothing does not change its rows). One subsection: 28
# points (below max_points = 30) and the HBP thresholds of fig4, so that the
# noise makes no break. The table gives what the paper never
# did: max deviation both ways (points to curve, curve to polyline), control
# points and integral |dk/ds|; fit_curvature draws curvature along arc length.
name: fig5_fit_after_smoothing
description: fit with vs without smoothing on a noisy arc, every fitter, both methods
stage: fit
datasets:
  - name: noisy_arc
    generator: circle
    seed: 5
    params: {radius_mm: 8, angle_rad: 1.6, points: 28, noise_mm: 0.004}
options:
  tolerance_mm: 0.02
  preprocess:
    hbp: {abs_angle_rad: 1.2, parallel_angle_rad: 1.0, long_line_mm: 1000, uneven_ratio: 1000}
    subsections: {min_points: 10, max_points: 30}
sweep:
  axes:
    method: [paper, span]
    fitter: [ceres, occ-bsc, occ-var, occ-p2b]
    preprocess.smoothing.enabled: [false, true]
figures: [fit_overlay, fit_curvature]
