#pragma once
// Circular-arc geometry for G2/G3 in the active plane: the centre from the
// R form, and LinuxCNC's rule for how far the start and end radii of an IJK
// arc may disagree. Coordinates are the two in-plane axes in mm, in the
// plane's (first, second) order: G17 (X, Y), G18 (Z, X), G19 (Y, Z), so that
// G2 is clockwise in that frame.

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>

#include "toolpath/toolpath.h"

namespace tpfit {

struct PlaneAxes {
  int first;   // index 0=X 1=Y 2=Z
  int second;
  int normal;  // the helix axis
};
PlaneAxes AxesOf(Plane plane);

// LinuxCNC 2.9 (interp_internal.hh) tolerance on |r_end - r_start|:
// 2 * 0.01 * sqrt(2) mm under G21 and 2 * 0.001 * sqrt(2) inch under G20.
inline const double kArcRadiusToleranceMm = 2.0 * 0.01 * std::sqrt(2.0);
inline const double kArcRadiusToleranceInch = 2.0 * 0.001 * std::sqrt(2.0);
// An error beyond this many tolerances is rejected even on a large arc.
constexpr double kArcRadiusHardLimitFactor = 100.0;
// Between one and kArcRadiusHardLimitFactor tolerances, the arc is rejected
// when the difference also exceeds this fraction of the start radius.
constexpr double kArcRadiusRelativeLimit = 0.001;
// R form: the half chord may exceed |R| by this relative amount (rounding)
// and is then clamped, as LinuxCNC does.
constexpr double kArcRadiusReachRelativeSlack = 1e-12;

inline double ArcRadiusToleranceMm(LengthUnits units) {
  return units == LengthUnits::kInch ? kArcRadiusToleranceInch * kMillimetresPerInch
                                     : kArcRadiusToleranceMm;
}

// Returns an explanation when the arc with this centre must be rejected
// (LinuxCNC's rule: |dr| > 100 tol, or |dr| > tol and |dr| > 0.1 % of r).
std::optional<std::string> CheckArcRadii(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                                         const Eigen::Vector2d& center, double tolerance_mm);

// Centre of the R-form arc from start to end; R > 0 takes the short way
// (at most half a turn), R < 0 the long way. Fails with an explanation when
// start equals end or |R| is too small to reach the end.
bool TryArcCenterFromRadius(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                            double radius_mm, bool clockwise, Eigen::Vector2d* center,
                            std::string* why);

}  // namespace tpfit
