#pragma once
// Printed names of the fitting enums (ceres_curve_fitter.h and
// control_point_fit.h). The option registry takes its choice strings from
// these functions, so a name means the same in --set, configs and reports.

#include "solvers/ceres_curve_fitter.h"
#include "solvers/control_point_fit.h"

namespace tpfit {

const char* KnotStrategyName(KnotStrategy strategy);
const char* KnotInsertionName(KnotInsertion insertion);
const char* FootPointModeName(FootPointMode mode);
const char* LinearSolverChoiceName(LinearSolverChoice choice);

}  // namespace tpfit
