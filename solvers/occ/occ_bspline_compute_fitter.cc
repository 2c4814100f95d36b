#include "solvers/occ/occ_bspline_compute_fitter.h"

#include <glog/logging.h>

#include <AppDef_BSplineCompute.hxx>
#include <Approx_ParametrizationType.hxx>

#include "geometry/cubic_degree.h"
#include "solvers/occ/occ_curve_conversion.h"
#include "solvers/occ/occ_fit_guard.h"
#include "solvers/occ/occ_multiline.h"
#include "solvers/occ/occ_parametrization.h"

namespace tpfit {

bool OccBSplineComputeOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* w) {
    if (why != nullptr) *why = w;
    return false;
  };
  if (num_iterations < 0) return fail("num_iterations must be >= 0");
  if (!(tolerance_2d > 0.0)) return fail("tolerance_2d must be > 0");
  if (continuity < 0 || continuity > kCubicDegree - 1) return fail("continuity must be in 0..2");
  return true;
}

OccBSplineComputeFitter::OccBSplineComputeFitter(const OccBSplineComputeOptions& options)
    : options_(options) {
  std::string why;
  CHECK(options_.IsValid(&why)) << why;
}

FitResult OccBSplineComputeFitter::Fit(const FitRequest& request) const {
  const OccBSplineComputeOptions& o = options_;
  return RunGuardedOccFit(Name(), request, [&o](const FitRequest& req, OccFitOutput* out) {
    FitResult* result = &out->result;
    std::string* failure = &out->failure;
    const OccEndConstraints ends = OccEndConstraintsFor(req);
    if (!ends.note.empty()) AppendFitNote(ends.note, result);
    const AppDef_MultiLine line = BuildOccMultiLine(req, ends);
    AppDef_BSplineCompute bsc(kCubicDegree, kCubicDegree, req.tolerance_mm, o.tolerance_2d,
                              o.num_iterations, o.cutting ? Standard_True : Standard_False,
                              ToOccParametrization(o.parametrization),
                              o.squares ? Standard_True : Standard_False);
    bsc.SetContinuity(o.continuity);
    bsc.SetConstraints(ends.first, ends.last);
    bsc.Perform(line);
    Standard_Real error_3d = -1.0;
    Standard_Real error_2d = -1.0;
    bsc.Error(error_3d, error_2d);
    result->reported_max_error_mm = error_3d;
    if (!bsc.IsAllApproximated()) AppendFitNote("OCC: not all points approximated", result);
    if (!bsc.IsToleranceReached()) AppendFitNote("OCC: tolerance not reached", result);
    const TColStd_Array1OfReal& parameters = bsc.Parameters();
    for (int i = parameters.Lower(); i <= parameters.Upper(); ++i) {
      out->point_parameters.push_back(parameters(i));
    }
    if (out->point_parameters.size() != req.points.size()) out->point_parameters.clear();
    return TryConvertMultiBSpCurve(bsc.Value(), 1, &result->curve, failure);
  });
}

}  // namespace tpfit
