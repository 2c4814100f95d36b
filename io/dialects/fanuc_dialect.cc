#include "io/dialects/fanuc_dialect.h"

#include <glog/logging.h>

#include "io/dialects/program_knots.h"

namespace tpfit {

void AppendFanucNurbsPiece(const SplinePiece& piece, const GcodeFormat& format,
                           std::vector<std::string>* lines) {
  const BSplineCurve& curve = piece.curve;
  CHECK(curve.degree >= 1 && curve.degree <= 3) << "Fanuc G06.2 takes degree 1..3, got "
                                                << curve.degree;
  const std::vector<double> knots = ProgramKnots(curve, format);
  const int n = curve.NumControlPoints();
  std::string line;
  for (int i = 0; i < n; ++i) {
    line.clear();
    if (i == 0) {
      line.append("G06.2 P");
      line.append(std::to_string(curve.degree + 1));
    }
    AppendWord('K', knots[i], format.knot_decimals, &line);
    format.AppendXyz(curve.control_points[i], &line);
    line.append(" R1.");
    if (i == 0) format.AppendFeed(piece.feed_mm_per_min, &line);
    lines->push_back(line);
  }
  for (std::size_t i = n; i < knots.size(); ++i) {
    line.clear();
    AppendWord('K', knots[i], format.knot_decimals, &line);
    lines->push_back(line);
  }
}

std::vector<std::string> WriteFanucNurbs(const std::vector<SplinePiece>& pieces,
                                         const GcodeFormat& format, bool restore_g1_mode) {
  std::vector<std::string> lines;
  for (const SplinePiece& piece : pieces) AppendFanucNurbsPiece(piece, format, &lines);
  if (restore_g1_mode && !pieces.empty()) lines.push_back("G1");
  return lines;
}

}  // namespace tpfit
