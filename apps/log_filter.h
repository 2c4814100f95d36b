#pragma once
// glog output of the tpfit command. Ceres's Levenberg-Marquardt loop logs a
// warning each time a trial step's linear solve fails ("Linear solver
// failure ... Unable to perform dense Cholesky factorization"), typically on
// a knot vector with a control point no sample reaches; the loop then
// raises its damping and retries, so the message is routine, not an error,
// and a whole-file fit printed dozens of them. They are counted and, unless
// --solver_warnings, left out of stderr; everything else glog logs is
// printed as before.

#include <cstddef>

namespace tpfit::apps {

// Routes glog to stderr through the filter (call once, after
// InitGoogleLogging; no log files are written).
void InstallLogFilter(bool show_solver_warnings);

// Ceres step-failure warnings left out so far.
std::size_t SuppressedSolverWarnings();

}  // namespace tpfit::apps
