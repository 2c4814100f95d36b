# Paper Figs 9 and 10: curvature on a whole real 3-D part before (G01) and
# after fitting, coloured on the part in 3-D (input left, fitted right), with
# curvature along arc length below; for the paper method and the span
# default. The part: the first G1 run of a surface finishing pass on an
# insole (gSender example, about 3,600 moves over a doubly curved surface),
# at 0.02 mm (about 2 eps of this file's CAM chordal tolerance, 0.0067 mm x
# 3: under the two-sided band the fit needs room to smooth). The table
# counts hard breaks, subsections, soft breaks, blends, fallbacks and G2
# defects (blend failures).
name: fig9_10_curvature
description: curvature before/after fitting on a real 3-D surface finish, both methods
stage: fit
datasets:
  - file: ../../data/gcode/gsender_insole_surface_finish.gcode
    params: {first_run: 0, num_runs: 1}
options:
  tolerance_mm: 0.02
sweep:
  axes:
    method: [paper, span]
figures: [curvature_3d]
