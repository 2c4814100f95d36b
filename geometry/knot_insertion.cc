#include "geometry/knot_insertion.h"

#include <algorithm>

namespace tpfit {

int KnotMultiplicity(const std::vector<double>& knots, double u) {
  return static_cast<int>(std::count(knots.begin(), knots.end(), u));
}

BSplineCurve InsertKnot(const BSplineCurve& curve, double u, int times) {
  CHECK_GE(times, 0);
  CHECK_LE(KnotMultiplicity(curve.knots, u) + times, curve.degree)
      << "inserting " << u << " " << times << " times";
  BSplineCurve out = curve;
  for (int r = 0; r < times; ++r) {
    InsertKnotOnce(&out.knots, out.degree, &out.control_points, u);
  }
  return out;
}

}  // namespace tpfit
