#include "solvers/occ/occ_variational_fitter.h"

#include <glog/logging.h>

#include <AppDef_Variational.hxx>
#include <AppParCurves_ConstraintCouple.hxx>
#include <AppParCurves_HArray1OfConstraintCouple.hxx>
#include <GeomAbs_Shape.hxx>
#include <TColStd_HArray1OfReal.hxx>

#include "geometry/bspline_kernel.h"
#include "solvers/occ/occ_continuity.h"
#include "solvers/occ/occ_curve_conversion.h"
#include "solvers/occ/occ_fit_guard.h"
#include "solvers/occ/occ_multiline.h"

namespace tpfit {
namespace {

// One couple per data point: the ends carry the request's constraints, every
// interior point is approximated only.
Handle(AppParCurves_HArray1OfConstraintCouple) MakeConstraints(int n,
                                                               const OccEndConstraints& ends) {
  Handle(AppParCurves_HArray1OfConstraintCouple) couples =
      new AppParCurves_HArray1OfConstraintCouple(1, n);
  for (int i = 1; i <= n; ++i) {
    AppParCurves_Constraint c = AppParCurves_NoConstraint;
    if (i == 1) c = ends.first;
    if (i == n) c = ends.last;
    couples->SetValue(i, AppParCurves_ConstraintCouple(i, c));
  }
  return couples;
}

}  // namespace

bool OccVariationalOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* w) {
    if (why != nullptr) *why = w;
    return false;
  };
  if (length_weight < 0 || curvature_weight < 0 || torsion_weight < 0) {
    return fail("criterion weights must be >= 0");
  }
  if (!(length_weight + curvature_weight + torsion_weight > 0)) {
    return fail("at least one criterion weight must be > 0");
  }
  // The converted curve must fit the project's B-spline kernel.
  if (max_degree < 1 || max_degree > kMaxBSplineDegree) return fail("max_degree out of 1..7");
  if (max_segments < 1) return fail("max_segments must be >= 1");
  if (continuity < 0 || continuity > 2) return fail("continuity must be in 0..2");
  if (num_iterations < 1) return fail("num_iterations must be >= 1");
  return true;
}

OccVariationalFitter::OccVariationalFitter(const OccVariationalOptions& options)
    : options_(options) {
  std::string why;
  CHECK(options_.IsValid(&why)) << why;
}

FitResult OccVariationalFitter::Fit(const FitRequest& request) const {
  const OccVariationalOptions& o = options_;
  return RunGuardedOccFit(Name(), request, [&o](const FitRequest& req, OccFitOutput* out) {
    FitResult* result = &out->result;
    std::string* failure = &out->failure;
    const int n = static_cast<int>(req.points.size());
    const OccEndConstraints ends = OccEndConstraintsFor(req);
    if (!ends.note.empty()) AppendFitNote(ends.note, result);
    const AppDef_MultiLine line = BuildOccMultiLine(req, ends);
    AppDef_Variational var(line, 1, n, MakeConstraints(n, ends), o.max_degree, o.max_segments,
                           ToOccContinuity(o.continuity),
                           o.with_min_max ? Standard_True : Standard_False,
                           o.with_cutting ? Standard_True : Standard_False, req.tolerance_mm,
                           o.num_iterations);
    var.SetWithMinMax(o.with_min_max ? Standard_True : Standard_False);
    var.SetCriteriumWeight(o.length_weight, o.curvature_weight, o.torsion_weight);
    if (!var.IsCreated()) {
      *failure = "AppDef_Variational not created (inconsistent input or options)";
      return false;
    }
    if (var.IsOverConstrained()) {
      *failure = "AppDef_Variational over-constrained";
      return false;
    }
    var.Approximate();
    if (!var.IsDone()) {
      *failure = "AppDef_Variational not done";
      return false;
    }
    result->reported_max_error_mm = var.MaxError();
    const Handle(TColStd_HArray1OfReal)& parameters = var.Parameters();
    if (!parameters.IsNull() && parameters->Length() == n) {
      for (int i = parameters->Lower(); i <= parameters->Upper(); ++i) {
        out->point_parameters.push_back(parameters->Value(i));
      }
    }
    return TryConvertMultiBSpCurve(var.Value(), 1, &result->curve, failure);
  });
}

}  // namespace tpfit
