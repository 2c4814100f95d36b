#include "io/dialects/sinumerik_dialect.h"

#include <glog/logging.h>

#include "io/dialects/program_knots.h"

namespace tpfit {

void AppendSinumerikBSplinePiece(const SplinePiece& piece, const GcodeFormat& format,
                                 std::vector<std::string>* lines) {
  const BSplineCurve& curve = piece.curve;
  const int p = curve.degree;
  CHECK(p == 2 || p == 3) << "Sinumerik BSPLINE takes SD=2 or SD=3, got degree " << p;
  const std::vector<double> knots = ProgramKnots(curve, format);
  const int n = curve.NumControlPoints();
  std::string line;
  for (int j = 1; j < n; ++j) {
    line.clear();
    if (j == 1) {
      line.append("BSPLINE SD=");
      line.append(std::to_string(p));
    }
    format.AppendXyz(curve.control_points[j], &line);
    line.append(" PL=");
    // Both knots are already rounded, so their difference prints exactly.
    AppendFixed(knots[j + p] - knots[j + p - 1], format.knot_decimals, &line);
    if (j == 1) format.AppendFeed(piece.feed_mm_per_min, &line);
    lines->push_back(line);
  }
  lines->push_back("G1");
}

std::vector<std::string> WriteSinumerikBSpline(const std::vector<SplinePiece>& pieces,
                                               const GcodeFormat& format) {
  std::vector<std::string> lines;
  for (const SplinePiece& piece : pieces) AppendSinumerikBSplinePiece(piece, format, &lines);
  return lines;
}

}  // namespace tpfit
