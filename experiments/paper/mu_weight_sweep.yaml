# What the paper never showed: the mu x bend weight (x torsion weight)
# sweep on corpus paths, its table and its trade-off front.
name: mu_weight_sweep
description: mu x bend x torsion weight on three short corpus paths
stage: fit
datasets:
  - file: ../../data/gcode/ledfloor_fusion360_small_contour.nc
  - file: ../../data/gcode/linuxcnc_lhchips_ballnose_finish.ngc
    params: {first_run: 0, num_runs: 2, max_moves: 300}
  - file: ../../data/gcode/gsender_sheeptile_fusion360_pocket_parallel.nc
    params: {first_run: 0, num_runs: 2, max_moves: 400}
options:
  method: paper  # the published pipeline (the default is the span method)
  tolerance_mm: 0.01
sweep:
  axes:
    preprocess.smoothing.mu: [0.3, 0.8]
    c2_fit.fit.bend_weight: [0.001, 0.03, 1.0]
    c2_fit.fit.torsion_weight: [0.0, 0.1]
figures: [tradeoff]
