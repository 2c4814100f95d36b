# Paper Figs 3 and 8: hard breaking points (by rule) and soft breaks
# (subsection cuts) on real tool paths. Preprocessing only, no smoothing.
name: fig3_8_hbp
description: HBPs and soft breaks on two corpus tool paths (stage preprocess)
stage: preprocess
datasets:
  - file: ../../data/gcode/ledfloor_fusion360_small_contour.nc
  - file: ../../data/gcode/linuxcnc_cereal_vcarve_lettering.ngc
    params: {first_run: 0, num_runs: 12}
options:
  method: paper  # the published pipeline (the default is the span method)
  preprocess: {smoothing: {enabled: false}}
figures: [hbp]
