# Paper Fig 4: point smoothing of a noisy polyline at several mu (convex
# form, exact solver). Higher mu keeps the points closer to the input.
name: fig4_smoothing_mu
description: smoothing a noisy sine polyline at five values of mu
stage: smooth
datasets:
  - name: noisy_sine
    generator: sine
    seed: 4
    params: {amplitude_mm: 3, length_mm: 12, points: 120, noise_mm: 0.03}
options:
  method: paper  # the published pipeline (the default is the span method)
  preprocess:
    smoothing: {form: convex, method: exact}
    subsections: {min_points: 10, max_points: 30}
sweep:
  axes:
    preprocess.smoothing.mu: [0.05, 0.2, 0.5, 0.8, 0.95]
figures: [smoothing]
