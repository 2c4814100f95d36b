#include "geometry/curve_operations.h"

#include <glog/logging.h>

#include <algorithm>

#include "geometry/knot_insertion.h"

namespace tpfit {

std::pair<BSplineCurve, BSplineCurve> SplitCurve(const BSplineCurve& curve, double u) {
  CHECK(u > curve.StartParameter() && u < curve.EndParameter())
      << "split parameter " << u << " outside the open range";
  const int p = curve.degree;
  const int present = KnotMultiplicity(curve.knots, u);
  CHECK_LE(present, p) << "knot " << u << " has multiplicity above the degree";
  const BSplineCurve refined = InsertKnot(curve, u, p - present);
  // u now occupies knots [first, first + p - 1].
  const int first = static_cast<int>(
      std::lower_bound(refined.knots.begin(), refined.knots.end(), u) - refined.knots.begin());
  BSplineCurve left, right;
  left.degree = right.degree = p;
  left.knots.assign(refined.knots.begin(), refined.knots.begin() + first);
  left.knots.insert(left.knots.end(), p + 1, u);
  left.control_points.assign(refined.control_points.begin(),
                             refined.control_points.begin() + first);
  right.knots.assign(p + 1, u);
  right.knots.insert(right.knots.end(), refined.knots.begin() + first + p, refined.knots.end());
  right.control_points.assign(refined.control_points.begin() + first - 1,
                              refined.control_points.end());
  return {std::move(left), std::move(right)};
}

BSplineCurve ReverseCurve(const BSplineCurve& curve) {
  BSplineCurve out;
  out.degree = curve.degree;
  const double sum = curve.StartParameter() + curve.EndParameter();
  out.knots.reserve(curve.knots.size());
  for (auto it = curve.knots.rbegin(); it != curve.knots.rend(); ++it) {
    out.knots.push_back(sum - *it);
  }
  out.control_points.assign(curve.control_points.rbegin(), curve.control_points.rend());
  return out;
}

BSplineCurve ReparametrizeCurve(const BSplineCurve& curve, double new_start, double new_end) {
  CHECK_LT(new_start, new_end);
  const double a = curve.StartParameter(), b = curve.EndParameter();
  const double scale = (new_end - new_start) / (b - a);
  BSplineCurve out = curve;
  for (double& k : out.knots) k = new_start + (k - a) * scale;
  // Pin the ends exactly (round-off in the map must not unclamp them).
  for (int i = 0; i <= out.degree; ++i) {
    out.knots[i] = new_start;
    out.knots[out.knots.size() - 1 - i] = new_end;
  }
  return out;
}

BSplineCurve ReparametrizeToUnitInterval(const BSplineCurve& curve) {
  return ReparametrizeCurve(curve, 0.0, 1.0);
}

}  // namespace tpfit
