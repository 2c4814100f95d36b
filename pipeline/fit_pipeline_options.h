#pragma once
// Every option of the fitting pipeline of paper section 3, in one struct with
// documented defaults: preprocessing (section 2), the C1 pre-fit
// "B-Spline0", re-sampling, the C2 fit "B-Spline1", G2 blending, and how the
// tolerance band is shared between the fit and the output discretisation.

#include <string>

#include "pipeline/preprocess_options.h"
#include "solvers/blend_options.h"
#include "solvers/ceres_curve_fitter.h"
#include "solvers/control_point_fit.h"

namespace tpfit {

struct PrefitOptions {
  bool enabled = true;  // false: re-sample the smoothed points' polyline instead
  // Control points of the C1 pre-fit per data point (dimensionless); at
  // least 4 control points. Interior knots are double (C1 at breakpoints).
  double control_points_per_point = 0.5;
  ControlPointFitOptions fit;  // energy weights etc. of the pre-fit
};

// Re-sampling on B-Spline0 by chord-deviation area: a curve piece of arc
// length h and curvature k deviates from its chord by the area k h^3 / 12,
// so intervals of equal area have h ~ k^(-1/3). Samples equidistribute
// integral (k(s) + k0)^(1/3) ds with k0 = flat_curvature_factor / L (L the
// piece length), so flat stretches still get samples.
struct ResampleOptions {
  double samples_per_point = 1.0;  // samples per data point of the subsection
  int min_samples = 8;             // least samples per subsection (count)
  double flat_curvature_factor = 1.0;  // k0 * L (dimensionless)
  int density_stations_per_span = 8;   // curvature stations per B-Spline0 span
};

struct FitPipelineOptions {
  // Every input G01 point must lie within this distance (mm) of the output.
  double tolerance_mm = 0.01;
  // Share of the tolerance given to the fine-G1 output's chord error (the
  // "g1" dialect); the curves themselves must meet (1 - share) * tolerance.
  double chord_share = 0.2;
  // The C2 fit of the re-sampled points aims at this share of the fit
  // tolerance, leaving room for the distance between smoothed and original
  // points; the original points are always checked against the full fit
  // tolerance afterwards.
  double sample_fit_share = 0.5;

  PreprocessOptions preprocess;
  PrefitOptions prefit;
  ResampleOptions resample;
  // The C2 stage: "ceres" (CeresCurveFitter with c2_fit) or an OCC baseline
  // ("occ-bsc", "occ-p2b", "occ-var").
  std::string fitter = "ceres";
  CeresCurveFitterOptions c2_fit;
  bool blend_enabled = true;
  BlendOptions blend;

  // Worker threads for runs / hard-break spans; 0 = all cores. The output
  // is identical for any count.
  int threads = 0;

  // The tolerance the curves must meet.
  double FitToleranceMm() const { return tolerance_mm * (1.0 - chord_share); }
  bool IsValid(std::string* why) const;
};

}  // namespace tpfit
