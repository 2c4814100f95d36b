#include "solvers/occ/occ_points_to_bspline_fitter.h"

#include <glog/logging.h>

#include <GeomAPI_PointsToBSpline.hxx>
#include <GeomAbs_Shape.hxx>

#include "geometry/cubic_degree.h"
#include "solvers/occ/occ_continuity.h"
#include "solvers/occ/occ_curve_conversion.h"
#include "solvers/occ/occ_fit_guard.h"

namespace tpfit {
namespace {

// What this method cannot honour, said rather than silently dropped.
void NoteUnsupportedRequest(const FitRequest& req, FitResult* result) {
  if (!req.fix_start_point || !req.fix_end_point) {
    AppendFitNote("free ends not supported: GeomAPI_PointsToBSpline always passes through "
                  "the end points",
                  result);
  }
  if (req.start_tangent.has_value() || req.end_tangent.has_value()) {
    AppendFitNote("requested end tangents ignored: GeomAPI_PointsToBSpline has no tangent "
                  "constraints",
                  result);
  }
  if (req.tolerance_mm <= kOccPointsToBSplinePlainSquaresToleranceMm) {
    AppendFitNote("tol <= 1e-3 mm: OCC uses plain least squares without parameter "
                  "optimisation (curvature spikes seen on noisy points)",
                  result);
  }
}

}  // namespace

bool OccPointsToBSplineOptions::IsValid(std::string* why) const {
  if (continuity < 0 || continuity > kCubicDegree - 1) {
    if (why != nullptr) *why = "continuity must be in 0..2";
    return false;
  }
  return true;
}

OccPointsToBSplineFitter::OccPointsToBSplineFitter(const OccPointsToBSplineOptions& options)
    : options_(options) {
  std::string why;
  CHECK(options_.IsValid(&why)) << why;
}

FitResult OccPointsToBSplineFitter::Fit(const FitRequest& request) const {
  const OccPointsToBSplineOptions& o = options_;
  return RunGuardedOccFit(Name(), request, [&o](const FitRequest& req, OccFitOutput* out) {
    FitResult* result = &out->result;
    std::string* failure = &out->failure;
    NoteUnsupportedRequest(req, result);
    const TColgp_Array1OfPnt points = ToOccPoints(req.points);
    GeomAPI_PointsToBSpline p2b(points, ToOccParametrization(o.parametrization), kCubicDegree,
                                kCubicDegree, ToOccContinuity(o.continuity), req.tolerance_mm);
    if (!p2b.IsDone()) {
      *failure = "GeomAPI_PointsToBSpline not done";
      return false;
    }
    if (!TryConvertOccCurve(p2b.Curve(), &result->curve, failure)) return false;
    // OCC keeps its parameters private: its initial ones are the best hint.
    out->point_parameters = InitialParameters(req.points, o.parametrization,
                                              result->curve.StartParameter(),
                                              result->curve.EndParameter());
    return true;
  });
}

}  // namespace tpfit
