#pragma once
// Builds the AppDef_MultiLine (one 3-D point per multi-point) that
// AppDef_BSplineCompute and AppDef_Variational approximate, with the request's
// end constraints: a fixed end is an AppParCurves_PassPoint, a fixed end with
// a requested tangent an AppParCurves_TangencyPoint (the unit tangent is
// stored in that end's AppDef_MultiPointConstraint, which OCC reads), a free
// end AppParCurves_NoConstraint. A tangent on a free end is not imposed.

#include <string>

#include <AppDef_MultiLine.hxx>
#include <AppParCurves_Constraint.hxx>

#include "solvers/curve_fitter.h"

namespace tpfit {

struct OccEndConstraints {
  AppParCurves_Constraint first = AppParCurves_NoConstraint;
  AppParCurves_Constraint last = AppParCurves_NoConstraint;
  std::string note;  // e.g. why a requested tangent is not imposed; "" if none
};

OccEndConstraints OccEndConstraintsFor(const FitRequest& request);

// The request's points as a multi-line, tangents attached where `ends` asks
// for AppParCurves_TangencyPoint.
AppDef_MultiLine BuildOccMultiLine(const FitRequest& request, const OccEndConstraints& ends);

}  // namespace tpfit
