// Sinumerik POLY: no interpreter is available, so the emitted text is read
// back by a reader written from the documented convention (a block ends at
// its end position; f(p) = a0 + a1 p + a2 p^2 + a3 p^3 on p in [0, PL],
// PL = 1 when not programmed) and evaluated as polynomials, independently of
// the writer's own Bezier conversion, against the original curve.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "io/dialects/sinumerik_poly_dialect.h"
#include "tests/io/dialect_test_support.h"

namespace tpfit {
namespace {

// One block as read: per axis the end point and a2, a3 (missing = 0), PL.
struct ReadBlock {
  Eigen::Vector3d end = Eigen::Vector3d::Constant(std::nan(""));
  Eigen::Vector3d a2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d a3 = Eigen::Vector3d::Zero();
  double pl = 1.0;
  bool has_poly = false;
  double feed = 0.0;
};

int AxisIndex(char c) { return c == 'X' ? 0 : c == 'Y' ? 1 : 2; }

// Reads "[POLY] {PO[A]=(e[,a2[,a3]]) | A<e>}... [PL=..] [F..]" lines up to "G1"
// (space-separated words, as the manuals print them).
std::vector<ReadBlock> ReadPoly(const std::vector<std::string>& lines) {
  std::vector<ReadBlock> out;
  for (const std::string& line : lines) {
    if (line == "G1") break;
    ReadBlock b;
    std::istringstream words(line);
    for (std::string w; words >> w;) {
      if (w == "POLY") {
        b.has_poly = true;
      } else if (w.rfind("PO[", 0) == 0 && w.size() > 7 && w.substr(4, 3) == "]=(" &&
                 w.back() == ')') {
        const int a = AxisIndex(w[3]);
        std::vector<double> v;
        std::istringstream list(w.substr(7, w.size() - 8));
        for (std::string item; std::getline(list, item, ',');) v.push_back(std::stod(item));
        EXPECT_GE(v.size(), 2u) << "PO[] without a coefficient: " << line;
        EXPECT_LE(v.size(), 3u) << "a cubic has two coefficients: " << line;
        if (v.empty()) continue;
        b.end[a] = v[0];
        if (v.size() > 1) b.a2[a] = v[1];
        if (v.size() > 2) b.a3[a] = v[2];
      } else if (w.rfind("PL=", 0) == 0) {
        b.pl = std::stod(w.substr(3));
      } else if (w[0] == 'F') {
        b.feed = std::stod(w.substr(1));
      } else if (w[0] == 'X' || w[0] == 'Y' || w[0] == 'Z') {
        b.end[AxisIndex(w[0])] = std::stod(w.substr(1));
      } else {
        ADD_FAILURE() << "unread word '" << w << "' in: " << line;
      }
    }
    EXPECT_TRUE(b.end.allFinite()) << "an axis without an end point: " << line;
    out.push_back(b);
  }
  return out;
}

// The polynomial of block b from a0, at p = t PL, in program units.
Eigen::Vector3d EvaluateBlock(const ReadBlock& b, const Eigen::Vector3d& a0, double t) {
  const double L = b.pl;
  const Eigen::Vector3d a1 = (b.end - a0 - b.a2 * L * L - b.a3 * L * L * L) / L;
  const double p = t * L;
  return a0 + a1 * p + b.a2 * p * p + b.a3 * p * p * p;
}

GcodeFormat Format(LengthUnits units, int decimals) {
  GcodeFormat f;
  f.units = units;
  f.coordinate_decimals = decimals;
  return f;
}

// Printing bound of one point of the path (mm): kSinumerikPolyRoundingFactor
// half units of the last decimal on each of three axes.
double PolyBoundMm(const GcodeFormat& f) {
  const double unit = f.units == LengthUnits::kInch ? kMillimetresPerInch : 1.0;
  return kSinumerikPolyRoundingFactor * std::sqrt(3.0) * 0.5 * std::pow(10.0, -f.coordinate_decimals) *
         unit;
}

TEST(SinumerikPolyDialect, ReadBackPolynomialsGiveTheCurveSpanBySpan) {
  for (const LengthUnits units : {LengthUnits::kMillimetre, LengthUnits::kInch}) {
    const double to_mm = units == LengthUnits::kInch ? kMillimetresPerInch : 1.0;
    for (const int decimals : {4, 6}) {
      const GcodeFormat format = Format(units, decimals);
      for (const BSplineCurve& curve : {dialect_test::SpatialCubic(), dialect_test::PlanarCubic(),
                                        dialect_test::PlanarQuadratic()}) {
        const std::vector<std::string> lines = WriteSinumerikPoly({{curve, 1000.0}}, format);
        const std::vector<double> breaks = curve.Breakpoints();
        // One block per knot span (the double knot of SpatialCubic is one
        // breakpoint), then G1.
        ASSERT_EQ(lines.size(), breaks.size()) << lines.front();
        EXPECT_EQ(lines.back(), "G1");
        const std::vector<ReadBlock> blocks = ReadPoly(lines);
        ASSERT_EQ(blocks.size() + 1, breaks.size());
        EXPECT_TRUE(blocks.front().has_poly);
        EXPECT_NEAR(blocks.front().feed * to_mm, 1000.0, 0.05 * to_mm);
        for (std::size_t k = 1; k < blocks.size(); ++k) EXPECT_FALSE(blocks[k].has_poly);
        // The control starts at the current position: the curve's start as
        // the previous block printed it.
        Eigen::Vector3d a0 = curve.Evaluate(curve.StartParameter()) / to_mm;
        for (int a = 0; a < 3; ++a) a0[a] = RoundToDecimals(a0[a], decimals);
        double worst = 0.0;
        for (std::size_t k = 0; k < blocks.size(); ++k) {
          for (int i = 0; i <= 200; ++i) {
            const double t = i / 200.0;
            const double u = breaks[k] + t * (breaks[k + 1] - breaks[k]);
            worst = std::max(worst, (curve.Evaluate(u) - to_mm * EvaluateBlock(blocks[k], a0, t)).norm());
          }
          a0 = blocks[k].end;
        }
        EXPECT_LE(worst, PolyBoundMm(format)) << decimals << " decimals";
        // The bound is not vacuous: 4 decimals do move the path.
        if (decimals == 4) {
          EXPECT_GT(worst, 0.05 * PolyBoundMm(format));
        }
      }
    }
  }
}

TEST(SinumerikPolyDialect, PrintedPathIsWhatTheReaderGets) {
  const GcodeFormat format = Format(LengthUnits::kInch, 4);
  const BSplineCurve curve = dialect_test::PlanarCubic();
  const BSplineCurve printed = PrintedSinumerikPolyCurve(curve, format);
  std::string why;
  ASSERT_TRUE(printed.IsValid(&why)) << why;
  const std::vector<ReadBlock> blocks = ReadPoly(WriteSinumerikPoly({{curve, 800.0}}, format));
  ASSERT_EQ(printed.Breakpoints().size(), blocks.size() + 1);
  Eigen::Vector3d a0 = printed.Evaluate(0.0) / kMillimetresPerInch;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    for (int i = 0; i <= 50; ++i) {
      const double t = i / 50.0;
      EXPECT_LT((printed.Evaluate(k + t) - kMillimetresPerInch * EvaluateBlock(blocks[k], a0, t)).norm(),
                1e-9);
    }
    a0 = blocks[k].end;
  }
}

// The spans of a C2 cubic meet G2 in the printed program: tangent direction
// and curvature vector agree across every block end, measured numerically
// on the read-back polynomials, up to what 6 decimals allow.
TEST(SinumerikPolyDialect, BlocksOfAC2CubicMeetG2) {
  const GcodeFormat format = Format(LengthUnits::kMillimetre, 6);
  const BSplineCurve curve = dialect_test::PlanarCubic();  // simple interior knots: C2
  const std::vector<ReadBlock> blocks = ReadPoly(WriteSinumerikPoly({{curve, 1000.0}}, format));
  ASSERT_GE(blocks.size(), 3u);
  const double h = 1e-4;
  // Curvature vector by central differences in arc length of the samples.
  auto curvature = [&](const ReadBlock& b, const Eigen::Vector3d& a0, double t, Eigen::Vector3d* tangent) {
    const Eigen::Vector3d p0 = EvaluateBlock(b, a0, t - h), p1 = EvaluateBlock(b, a0, t),
                          p2 = EvaluateBlock(b, a0, t + h);
    const Eigen::Vector3d d1 = (p2 - p0) / (2 * h), d2 = (p2 - 2 * p1 + p0) / (h * h);
    *tangent = d1.normalized();
    return Eigen::Vector3d(d1.cross(d2).cross(d1) / std::pow(d1.norm(), 4));
  };
  Eigen::Vector3d a0 = curve.Evaluate(curve.StartParameter());
  double worst_angle = 0.0, worst_curvature = 0.0, scale = 0.0;
  for (std::size_t k = 0; k + 1 < blocks.size(); ++k) {
    Eigen::Vector3d t_end, t_start;
    // Evaluate just inside each block: the polynomials extend smoothly, so
    // p = 1 + h on block k is its own analytic continuation.
    const Eigen::Vector3d k_end = curvature(blocks[k], a0, 1.0, &t_end);
    const Eigen::Vector3d k_start = curvature(blocks[k + 1], blocks[k].end, 0.0, &t_start);
    worst_angle = std::max(worst_angle, std::acos(std::min(1.0, t_end.dot(t_start))));
    worst_curvature = std::max(worst_curvature, (k_end - k_start).norm());
    scale = std::max(scale, k_end.norm());
    a0 = blocks[k].end;
  }
  EXPECT_LT(worst_angle, 1e-5);
  EXPECT_LT(worst_curvature, 1e-4 * scale + 1e-6);
  // A double knot (C1 only) shows as a curvature jump in the same measure.
  const std::vector<ReadBlock> c1 =
      ReadPoly(WriteSinumerikPoly({{dialect_test::SpatialCubic(), 1000.0}}, format));
  const BSplineCurve spatial = dialect_test::SpatialCubic();
  Eigen::Vector3d b0 = spatial.Evaluate(0.0), t1, t2;
  const std::size_t at_double = 1;  // breakpoints 0, 0.12, 0.3 (double), ...
  for (std::size_t k = 0; k < at_double; ++k) b0 = c1[k].end;
  const Eigen::Vector3d left = curvature(c1[at_double], b0, 1.0, &t1);
  const Eigen::Vector3d right = curvature(c1[at_double + 1], c1[at_double].end, 0.0, &t2);
  EXPECT_GT((left - right).norm(), 1e-3 * left.norm());
}

TEST(SinumerikPolyDialect, ConstantAxesAreWrittenAsPlainEndPoints) {
  // PlanarCubic lies at z = -1.5: Z has no coefficients on any block.
  const std::vector<std::string> lines =
      WriteSinumerikPoly({{dialect_test::PlanarCubic(), 1000.0}}, GcodeFormat());
  for (std::size_t k = 0; k + 1 < lines.size(); ++k) {
    EXPECT_EQ(lines[k].find("PO[Z]"), std::string::npos) << lines[k];
    EXPECT_NE(lines[k].find(" Z-1.5"), std::string::npos) << lines[k];
    EXPECT_NE(lines[k].find("PO[X]=("), std::string::npos) << lines[k];
  }
  EXPECT_EQ(lines.front().rfind("POLY PO[X]=(", 0), 0u) << lines.front();
}

}  // namespace
}  // namespace tpfit
