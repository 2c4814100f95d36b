# Paper Fig 5: fitting a noisy subsection with and without point smoothing,
# with the project's Ceres fitter and the OCC variational baseline.
name: fig5_fit_after_smoothing
description: fit with vs without smoothing on a noisy arc, ceres and occ-var
stage: fit
datasets:
  - name: noisy_arc
    generator: circle
    seed: 5
    params: {radius_mm: 8, angle_rad: 2.5, points: 80, noise_mm: 0.004}
options:
  method: paper  # the published pipeline (the default is the span method)
  tolerance_mm: 0.02
sweep:
  axes:
    fitter: [ceres, occ-var]
    preprocess.smoothing.enabled: [false, true]
figures: [fit_overlay]
