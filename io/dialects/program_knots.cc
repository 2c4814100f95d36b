#include "io/dialects/program_knots.h"

#include <glog/logging.h>

namespace tpfit {

std::vector<double> ProgramKnots(const BSplineCurve& curve, const GcodeFormat& format) {
  const std::vector<double> breaks = curve.Breakpoints();
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    length += (curve.Evaluate(breaks[i + 1]) - curve.Evaluate(breaks[i])).norm();
  }
  if (!(length > 0.0)) {
    // A closed single-span curve or a point: use the control polygon.
    for (int i = 0; i + 1 < curve.NumControlPoints(); ++i) {
      length += (curve.control_points[i + 1] - curve.control_points[i]).norm();
    }
  }
  length = FromMillimetres(length, format.units);
  const double u0 = curve.StartParameter();
  const double width = curve.EndParameter() - u0;
  CHECK_GT(width, 0.0);
  const double scale = length > 0.0 ? length / width : 1.0 / width;
  std::vector<double> knots(curve.knots.size());
  for (std::size_t i = 0; i < knots.size(); ++i) {
    knots[i] = RoundToDecimals((curve.knots[i] - u0) * scale, format.knot_decimals);
  }
  return knots;
}

}  // namespace tpfit
