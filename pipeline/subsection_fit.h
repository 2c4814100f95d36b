#pragma once
// The fitting stages of paper section 3 for one subsection: pre-fit
// (B-Spline0: C1 cubic with double interior knots on the smoothed points),
// re-sampling by chord-deviation area, and the C2 cubic fit of the samples
// (B-Spline1). The result is judged against the ORIGINAL (reduced) points
// in both directions (pipeline/band_fit.h); when it misses, the C2 fitter is run on
// the original points directly, and when that misses too the subsection
// stays a polyline through its original points (degree 1), reported.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "geometry/bspline_curve.h"
#include "pipeline/fit_pipeline_options.h"
#include "solvers/curve_fitter.h"

namespace tpfit {

struct SubsectionFitInput {
  std::vector<Eigen::Vector3d> original;  // reduced points, mm; ends are breaks
  std::vector<Eigen::Vector3d> smoothed;  // same size and ends as original
  std::optional<Eigen::Vector3d> start_tangent;  // unit, imposed at soft breaks
  std::optional<Eigen::Vector3d> end_tangent;
};

enum class SubsectionFitPath {
  kSmoothedResampled,  // smoothing -> B-Spline0 -> re-sampling -> B-Spline1
  kDirect,             // C2 fit of the original points (fallback)
  kPolyline,           // no cubic met the tolerance: the original points, degree 1
};
const char* SubsectionFitPathName(SubsectionFitPath path);

struct SubsectionFitResult {
  SubsectionFitPath path = SubsectionFitPath::kPolyline;
  BSplineCurve curve;             // cubic, or degree 1 for kPolyline
  double max_deviation_mm = 0.0;  // original points to curve, independent check
  double max_path_deviation_mm = 0.0;  // curve to the original polyline (proven bound)
  int num_samples = 0;            // re-sampled points (kSmoothedResampled)
  bool smoothing_scaled = false;  // smoothing moved points too far and was scaled back
  std::string message;            // why a fallback was taken
  // Why each stage was rejected (both can be set on one subsection).
  bool smoothed_failed_fit = false;     // no usable curve
  bool smoothed_failed_points = false;  // direction (a): points to curve
  bool smoothed_failed_path = false;    // direction (b): curve to polyline
  bool direct_failed_fit = false;
  bool direct_failed_points = false;
  bool direct_failed_path = false;
  int band_refinements = 0;  // re-fits with samples added where the curve left the band
};

SubsectionFitResult FitSubsection(const FitPipelineOptions& options, const CurveFitter& c2_fitter,
                                  const SubsectionFitInput& input);

// The polyline through `points` as a degree-1 B-spline with chord-length
// knots (points must be distinct neighbours).
BSplineCurve PolylineCurve(const std::vector<Eigen::Vector3d>& points);

// Max distance of `points` to `curve` (exact, geometry/point_curve_distance.h).
double MaxDeviation(const BSplineCurve& curve, const std::vector<Eigen::Vector3d>& points);

}  // namespace tpfit
