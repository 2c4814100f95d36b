# Paper Figs 3 and 8: hard breaking points (by rule: isAbsHBP corners,
# compound breaks, long lines, feed changes) and soft breaks (cuts of
# subsections longer than max_points) on real V-carve paths, where all of
# them occur: the whole LinuxCNC V-carve lettering job (66 runs) and the first 20
# runs of a Carbide Create V-carve. Preprocessing only, no smoothing. Both
# methods on the same points: the paper's rules by class, and the span
# default's hard breaks (its corner test and feed changes, column
# span_breaks) as open circles.
name: fig3_8_hbp
description: HBP classes and soft breaks on two real V-carve paths (stage preprocess)
stage: preprocess
datasets:
  - file: ../../data/gcode/linuxcnc_cereal_vcarve_lettering.ngc
  - file: ../../data/gcode/gsender_carbidecreate_vcarve.nc
    params: {first_run: 0, num_runs: 20}
options:
  method: paper
  preprocess: {smoothing: {enabled: false}, subsections: {min_points: 10, max_points: 30}}
figures: [hbp]
