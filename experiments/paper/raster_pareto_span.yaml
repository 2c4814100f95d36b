# The same study for the span method (the default): bend weight x tolerance
# (the span method fits the G01 points themselves, so mu does not apply).
# Same slices and figure as raster_pareto.yaml.
name: raster_pareto_span
description: bend weight x tolerance on slices of 7 raster files (span method)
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
  method: span
sweep:
  axes:
    span.c2_fit.fit.bend_weight: [0.01, 0.1, 1.0, 10.0]
    tolerance_mm: [0.01, 0.03, 0.1]
figures: [pareto]
