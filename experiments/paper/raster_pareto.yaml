# Parameter study on the 7 raster and surface files of the fit-quality
# issue, paper method: mu x bend weight x tolerance. Each file contributes
# a slice of 500-900 G1 moves (its first runs, each cut at 500 moves), so
# that the points run in minutes.
# The pareto figure: output blocks as a spline dialect would print them
# against integral |dk/ds|, the front over the points whose two-sided band
# holds (all of them, in the committed run). Run sharded, then merged
# (results/paper/README.md).
name: raster_pareto
description: mu x bend weight x tolerance on slices of 7 raster files (paper method)
stage: fit
datasets:
  - file: ../../data/gcode/linuxcnc_lhchips_ballnose_finish.ngc
    params: {num_runs: 15, max_moves: 500}
  - file: ../../data/gcode/gsender_insole_surface_finish.gcode
    params: {num_runs: 1, max_moves: 500}
  - file: ../../data/gcode/camotics_flower_mold_raster_inch.nc
    params: {num_runs: 1, max_moves: 500}
  - file: ../../data/gcode/camotics_cameo_relief_raster.nc
    params: {num_runs: 1, max_moves: 500}
  - file: ../../data/gcode/linuxcnc_stellabee_raster_finish_inch.ngc
    params: {num_runs: 25, max_moves: 500}
  - file: ../../data/gcode/camotics_tiger_relief_raster.nc
    params: {num_runs: 8, max_moves: 500}
  - file: ../../data/gcode/gsender_mb31_relief_raster.nc
    params: {num_runs: 2, max_moves: 500}
options:
  method: paper
sweep:
  axes:
    preprocess.smoothing.mu: [0.3, 0.8]
    c2_fit.fit.bend_weight: [0.01, 0.1, 1.0]
    tolerance_mm: [0.01, 0.03, 0.1]
figures: [pareto]
