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
  // Coarse search: each knot span gets enough evenly spaced samples that
  // consecutive ones are at most this far apart along the span's control
  // polygon (which bounds the span's arc length), and at least
  // min_samples_per_span; the whole curve at most max_samples. The spacing
  // only has to put a sample in the foot point's basin for Newton, so it is
  // far coarser than any tolerance; cost is points x samples.
  double max_sample_spacing_mm = 0.05;
  int min_samples_per_span = 8;
  int max_samples = 20000;
  int newton_steps = 6;  // foot-point refinement steps from the best sample

  bool IsValid(std::string* why) const;
};

// Max over `points` of an approximate distance to `curve` in mm: coarse
// sampling, then Newton refinement of the foot point (clamped to the
// parameter range). Every candidate is a point on the curve, so the result
// is never below the true distance; it can be above it only where
// max_samples capped the sampling or Newton found a local minimum.
// `parameter_hints`, if not empty, holds one curve parameter per point (e.g.
// the parameters OCC assigned): Newton also starts there, which finds the
// foot point on wildly looping curves that coarse sampling misses.
double EstimateMaxDeviationMm(const BSplineCurve& curve,
                              const std::vector<Eigen::Vector3d>& points,
                              const std::vector<double>& parameter_hints = {},
                              const DeviationEstimateOptions& options = {});

}  // namespace tpfit
