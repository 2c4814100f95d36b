#pragma once
// A cheap, fitter-side sanity check of an OCC result: roughly how far the
// data points lie from the returned curve. It exists because OCC methods can
// report success while being far off (e.g. AppDef_Variational "done" with one
// useless span). It is NOT the tolerance verdict: that is the independent
// check in evaluation/. Only used to attach a warning to FitResult.message.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/bspline_curve.h"

namespace tpfit {

struct DeviationEstimateOptions {
  int samples_per_span = 16;  // curve samples per knot span for the coarse search
  int min_samples = 256;      // lower bound on the total number of samples
  int newton_steps = 6;       // foot-point refinement steps from the best sample

  bool IsValid(std::string* why) const;
};

// Max over `points` of an approximate distance to `curve` in mm: coarse
// sampling, then Newton refinement of the foot point (clamped to the
// parameter range). Never below the true distance by more than rounding.
double EstimateMaxDeviationMm(const BSplineCurve& curve,
                              const std::vector<Eigen::Vector3d>& points,
                              const DeviationEstimateOptions& options = {});

}  // namespace tpfit
