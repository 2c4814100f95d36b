#include "io/dialects/sinumerik_poly_dialect.h"

#include <glog/logging.h>

#include "io/dialects/number_format.h"

namespace tpfit {
namespace {

Eigen::Vector3d ToProgram(const Eigen::Vector3d& v_mm, LengthUnits units) {
  return {FromMillimetres(v_mm.x(), units), FromMillimetres(v_mm.y(), units),
          FromMillimetres(v_mm.z(), units)};
}

Eigen::Vector3d Rounded(const Eigen::Vector3d& v, int decimals) {
  return {RoundToDecimals(v.x(), decimals), RoundToDecimals(v.y(), decimals),
          RoundToDecimals(v.z(), decimals)};
}

// " PO[X]=(xe,a2,a3)", without trailing zero coefficients; " X<xe>" when
// both are zero (a linear axis).
void AppendAxis(char axis, double end, double a2, double a3, int decimals, std::string* line) {
  if (a2 == 0.0 && a3 == 0.0) {
    AppendWord(axis, end, decimals, line);
    return;
  }
  line->append(" PO[");
  line->push_back(axis);
  line->append("]=(");
  AppendFixed(end, decimals, line);
  line->push_back(',');
  AppendFixed(a2, decimals, line);
  if (a3 != 0.0) {
    line->push_back(',');
    AppendFixed(a3, decimals, line);
  }
  line->push_back(')');
}

}  // namespace

std::vector<SinumerikPolyBlock> SinumerikPolyBlocks(const BSplineCurve& curve,
                                                    const GcodeFormat& format) {
  CHECK(curve.degree == 2 || curve.degree == 3)
      << "Sinumerik POLY pieces are cubic or quadratic, got degree " << curve.degree;
  const std::vector<double> breaks = curve.Breakpoints();
  std::vector<SinumerikPolyBlock> blocks;
  blocks.reserve(breaks.size());
  const int d = format.coordinate_decimals;
  for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
    const double h = breaks[s + 1] - breaks[s];
    if (!(h > 0.0)) continue;
    // Taylor coefficients at the span start in t = (u - u_s) / h: exact for
    // a polynomial of degree <= 3 (the derivatives are right-sided there).
    Eigen::Vector3d dv[4];
    curve.EvaluateDerivatives(breaks[s], 3, dv);
    SinumerikPolyBlock b;
    b.end = Rounded(ToProgram(curve.Evaluate(breaks[s + 1]), format.units), d);
    b.a2 = Rounded(ToProgram(dv[2] * (h * h / 2.0), format.units), d);
    b.a3 = curve.degree == 3 ? Rounded(ToProgram(dv[3] * (h * h * h / 6.0), format.units), d)
                             : Eigen::Vector3d::Zero();
    blocks.push_back(b);
  }
  return blocks;
}

BSplineCurve SinumerikPolyPath(const Eigen::Vector3d& start_program,
                               const std::vector<SinumerikPolyBlock>& blocks,
                               const GcodeFormat& format) {
  CHECK(!blocks.empty());
  BSplineCurve c;
  c.degree = 3;
  c.knots.assign(4, 0.0);
  Eigen::Vector3d a0 = start_program;
  c.control_points.push_back(a0);
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const SinumerikPolyBlock& b = blocks[k];
    const Eigen::Vector3d a1 = b.end - a0 - b.a2 - b.a3;
    // Power basis on [0, 1] to Bezier control points.
    c.control_points.push_back(a0 + a1 / 3.0);
    c.control_points.push_back(a0 + 2.0 * a1 / 3.0 + b.a2 / 3.0);
    c.control_points.push_back(b.end);
    const double knot = static_cast<double>(k + 1);
    c.knots.insert(c.knots.end(), k + 1 < blocks.size() ? 3 : 4, knot);
    a0 = b.end;
  }
  for (Eigen::Vector3d& p : c.control_points) {
    for (int a = 0; a < 3; ++a) p[a] = ToMillimetres(p[a], format.units);
  }
  return c;
}

BSplineCurve PrintedSinumerikPolyCurve(const BSplineCurve& curve, const GcodeFormat& format) {
  const Eigen::Vector3d start =
      Rounded(ToProgram(curve.Evaluate(curve.StartParameter()), format.units),
              format.coordinate_decimals);
  return SinumerikPolyPath(start, SinumerikPolyBlocks(curve, format), format);
}

void AppendSinumerikPolyPiece(const SplinePiece& piece, const GcodeFormat& format,
                              std::vector<std::string>* lines) {
  const std::vector<SinumerikPolyBlock> blocks = SinumerikPolyBlocks(piece.curve, format);
  const int d = format.coordinate_decimals;
  std::string line;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const SinumerikPolyBlock& b = blocks[k];
    line.clear();
    if (k == 0) line.append("POLY");
    AppendAxis('X', b.end.x(), b.a2.x(), b.a3.x(), d, &line);
    AppendAxis('Y', b.end.y(), b.a2.y(), b.a3.y(), d, &line);
    AppendAxis('Z', b.end.z(), b.a2.z(), b.a3.z(), d, &line);
    if (k == 0) format.AppendFeed(piece.feed_mm_per_min, &line);
    if (!line.empty() && line.front() == ' ') line.erase(0, 1);
    lines->push_back(line);
  }
  lines->push_back("G1");
}

std::vector<std::string> WriteSinumerikPoly(const std::vector<SplinePiece>& pieces,
                                            const GcodeFormat& format) {
  std::vector<std::string> lines;
  for (const SplinePiece& piece : pieces) AppendSinumerikPolyPiece(piece, format, &lines);
  return lines;
}

}  // namespace tpfit
