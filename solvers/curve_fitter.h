#pragma once
// The one interface every subsection fitter implements: the project's Ceres
// fitter and each OpenCASCADE baseline alike, so the pipeline, `tpfit compare`
// and the sweeps can run any of them on the same points. A fitter's own error
// report is informational only: callers judge the curve with the independent
// tolerance check (evaluation/), never by what the fitter says.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/bspline_curve.h"

namespace tpfit {

struct FitRequest {
  // Ordered data points in mm (at least 2). The curve starts at the first
  // and ends at the last when the corresponding end is fixed.
  std::vector<Eigen::Vector3d> points;
  double tolerance_mm = 0.01;  // max allowed distance of every point to the curve
  bool fix_start_point = true;  // curve passes exactly through points.front()
  bool fix_end_point = true;    // curve passes exactly through points.back()
  // Unit tangent directions to impose at the ends, if any.
  std::optional<Eigen::Vector3d> start_tangent;
  std::optional<Eigen::Vector3d> end_tangent;
  // Most control points the caller accepts (0: the fitter's own cap). A
  // fitter that needs more reports the fit as not usable.
  int max_control_points = 0;
  // When not empty: fit on exactly this clamped cubic knot vector on [0, 1],
  // one knot vector and no refinement (only fitters whose
  // FitsOnGivenKnots() is true; others report the fit as not usable).
  std::vector<double> knots;
  // With knots: the first u_i of the points (ascending, in [0, 1]; e.g. the
  // points projected on a previous fit); empty: chord length.
  std::vector<double> parameters;
  // With knots: relative weights of the points in the fit (> 0, one per
  // point; empty: all equal).
  std::vector<double> point_weights;
};

struct FitResult {
  bool usable = false;    // a curve was produced (not yet a tolerance verdict)
  std::string message;    // why not usable, or notes (e.g. "cap hit")
  BSplineCurve curve;
  double reported_max_error_mm = -1.0;  // the fitter's own claim; -1 if none
  // The final parameters u_i of request.points on `curve` when the fitter
  // has them (ceres); empty otherwise.
  std::vector<double> parameters;
  double seconds = 0.0;                 // wall time of Fit()
  int iterations = 0;                   // solver iterations or refinement rounds
};

class CurveFitter {
 public:
  virtual ~CurveFitter() = default;
  // Stable identifier used on the command line and in tables, e.g. "ceres",
  // "occ-bsc", "occ-var", "occ-p2b".
  virtual std::string Name() const = 0;
  // Never throws: failures come back as usable = false with a message.
  virtual FitResult Fit(const FitRequest& request) const = 0;
  // Whether Fit honours FitRequest::knots.
  virtual bool FitsOnGivenKnots() const { return false; }
};

}  // namespace tpfit
