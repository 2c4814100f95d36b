#pragma once
// Analytic differential properties of a B-spline path (the second, labelled
// column of the evaluation): consecutive curves (e.g. the fitted pieces of
// one G1 run) evaluated at the stations of station_sampling.h, each station
// on the curve and parameter it records (a join: the curve that ends there;
// an interior knot: the span that starts there). s_mm is the chord length
// of the stations, as in the finite-difference samples, so that both line
// up. With d1, d2, d3 the parameter derivatives, v = |d1| and c = d1 x d2:
//   k = |c| / v^3,  T = d1 / v,  B = c / |c|,  tau = c . d3 / |c|^2,
//   dk/ds = (c . (d1 x d3) / (|c| v^3) - 3 |c| (d1 . d2) / v^5) / v,
//   J = |C'''(s)| = sqrt(k^4 + (dk/ds)^2 + k^2 tau^2)   (Frenet: C''' = -k^2 T + k' N + k tau B).
// Where k <= min_curvature_per_mm, B is zero and tau is NaN (no osculating
// plane); dk/ds there is the limit |d1 x d3| / v^4.

#include <vector>

#include "evaluation/differential_samples.h"
#include "evaluation/evaluation_options.h"
#include "evaluation/station_sampling.h"
#include "geometry/bspline_curve.h"

namespace tpfit {

DifferentialSamples ComputeSplineDifferentials(const std::vector<BSplineCurve>& curves,
                                               const Stations& stations,
                                               const EvaluationOptions& options);

// The second derivative and the curvature vector k N compared from both sides
// of every interior knot of every curve and of every join between
// consecutive curves.
struct KnotJump {
  std::size_t curve = 0;   // the curve (for a join: the curve that starts there)
  double u = 0.0;          // parameter in that curve
  double s_mm = 0.0;       // arc length along the whole path
  bool is_join = false;    // between two curves rather than inside one
  double second_derivative_jump_mm = 0.0;     // |C''(u+) - C''(u-)| (parameter derivative)
  double curvature_vector_jump_per_mm = 0.0;  // |kN(u+) - kN(u-)|
};

std::vector<KnotJump> MeasureKnotJumps(const std::vector<BSplineCurve>& curves);

}  // namespace tpfit
