# Paper Figs 9 and 10: curvature colour plot of a tool path before (G01,
# finite differences) and after fitting (splines, analytic).
name: fig9_10_curvature
description: curvature before/after fitting on the small Fusion 360 contour
stage: fit
datasets:
  - file: ../../data/gcode/ledfloor_fusion360_small_contour.nc
options:
  method: paper  # the published pipeline (the default is the span method)
  tolerance_mm: 0.01
figures: [curvature]
