// Fanuc G06.2 and Sinumerik BSPLINE: no interpreter is available, so the
// emitted text is read back (knots + control points) by a reader written
// from the documented conventions and evaluated against the original.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/dialects/fanuc_dialect.h"
#include "io/dialects/sinumerik_dialect.h"
#include "tests/io/dialect_test_support.h"

namespace tpfit {
namespace {

using dialect_test::ParseWords;
using dialect_test::Words;

constexpr int kSamples = 2000;
// 6 coordinate and 6 knot decimals; knots are in program length units, so a
// rounded knot moves the path by about its rounding.
constexpr double kReadBackToleranceMm = 2e-5;

GcodeFormat FineFormat(LengthUnits units) {
  GcodeFormat f;
  f.units = units;
  f.coordinate_decimals = 6;
  f.knot_decimals = 6;
  return f;
}

// Largest distance between original(u) and read(s) with s the linear map of
// the parameter ranges; `scale` converts the read curve to mm.
double MaxDeviation(const BSplineCurve& original, const BSplineCurve& read, double scale) {
  std::string why;
  EXPECT_TRUE(read.IsValid(&why)) << why;
  double worst = 0.0;
  for (int i = 0; i <= kSamples; ++i) {
    const double f = static_cast<double>(i) / kSamples;
    const double u = original.StartParameter() + f * (original.EndParameter() - original.StartParameter());
    const double s = read.StartParameter() + f * (read.EndParameter() - read.StartParameter());
    worst = std::max(worst, (original.Evaluate(u) - scale * read.Evaluate(s)).norm());
  }
  return worst;
}

// Fanuc: control point blocks "[G06.2 P.] K X Y Z R" then knot-only blocks.
BSplineCurve ReadFanuc(const std::vector<std::string>& lines, double* feed) {
  BSplineCurve c;
  for (const std::string& line : lines) {
    if (line == "G1") break;
    const Words w = ParseWords(line);
    if (w.Has("G")) {
      EXPECT_EQ(w.Get("G"), 6.2) << line;
      EXPECT_TRUE(c.knots.empty()) << "G06.2 only on the first block";
      c.degree = static_cast<int>(w.Get("P")) - 1;
      *feed = w.Get("F");
    }
    c.knots.push_back(w.Get("K"));
    if (w.Has("X")) {
      EXPECT_EQ(c.knots.size(), c.control_points.size() + 1) << "control point after knot-only block";
      EXPECT_EQ(w.Get("R"), 1.0);
      c.control_points.emplace_back(w.Get("X"), w.Get("Y"), w.Get("Z"));
    }
  }
  return c;
}

// Sinumerik (the convention assumed in sinumerik_dialect.h): P0 is the
// current position, block j programs P_j with PL = u_{j+p} - u_{j+p-1}.
BSplineCurve ReadSinumerik(const std::vector<std::string>& lines, const Eigen::Vector3d& start,
                           double* feed) {
  BSplineCurve c;
  c.control_points = {start};
  for (const std::string& line : lines) {
    if (line == "G1") break;
    const Words w = ParseWords(line);
    if (!w.flags.empty()) {
      EXPECT_EQ(w.flags, std::vector<std::string>{"BSPLINE"}) << line;
      EXPECT_EQ(c.control_points.size(), 1u) << "BSPLINE only on the first block";
      c.degree = static_cast<int>(w.Get("SD"));
      c.knots.assign(c.degree + 1, 0.0);
      *feed = w.Get("F");
    }
    c.control_points.emplace_back(w.Get("X"), w.Get("Y"), w.Get("Z"));
    c.knots.push_back(c.knots.back() + w.Get("PL"));
  }
  c.knots.push_back(c.knots.back());  // the last end knot repeats
  return c;
}

TEST(FanucDialect, ReadBackKnotsAndControlPointsGiveTheCurve) {
  for (const LengthUnits units : {LengthUnits::kMillimetre, LengthUnits::kInch}) {
    const double to_mm = units == LengthUnits::kInch ? kMillimetresPerInch : 1.0;
    for (const BSplineCurve& curve :
         {dialect_test::SpatialCubic(), dialect_test::PlanarCubic(), dialect_test::PlanarQuadratic()}) {
      const std::vector<std::string> lines =
          WriteFanucNurbs({{curve, 1000.0}}, FineFormat(units), /*restore_g1_mode=*/true);
      EXPECT_EQ(lines.back(), "G1");
      const std::size_t knot_only = static_cast<std::size_t>(curve.degree + 1);
      for (std::size_t k = lines.size() - 1 - knot_only; k + 1 < lines.size(); ++k) {
        EXPECT_EQ(lines[k][0], 'K') << lines[k];
        EXPECT_EQ(lines[k].find(' '), std::string::npos) << lines[k];
      }
      double feed = 0.0;
      const BSplineCurve read = ReadFanuc(lines, &feed);
      EXPECT_EQ(read.degree, curve.degree);
      EXPECT_EQ(read.control_points.size(), curve.control_points.size());
      EXPECT_NEAR(feed * to_mm, 1000.0, 0.05 * to_mm);
      EXPECT_LE(MaxDeviation(curve, read, to_mm), kReadBackToleranceMm);
    }
  }
}

TEST(SinumerikDialect, ReadBackPlIntervalsAndControlPointsGiveTheCurve) {
  for (const LengthUnits units : {LengthUnits::kMillimetre, LengthUnits::kInch}) {
    const double to_mm = units == LengthUnits::kInch ? kMillimetresPerInch : 1.0;
    for (const BSplineCurve& curve :
         {dialect_test::SpatialCubic(), dialect_test::PlanarCubic(), dialect_test::PlanarQuadratic()}) {
      const std::vector<std::string> lines =
          WriteSinumerikBSpline({{curve, 1000.0}}, FineFormat(units));
      EXPECT_EQ(lines.front().rfind("BSPLINE SD=" + std::to_string(curve.degree) + " ", 0), 0u);
      EXPECT_EQ(lines.back(), "G1");
      EXPECT_EQ(lines.size(), curve.control_points.size());  // n-1 blocks + G1
      double feed = 0.0;
      const Eigen::Vector3d start = curve.control_points.front() / to_mm;
      const BSplineCurve read = ReadSinumerik(lines, start, &feed);
      EXPECT_EQ(read.degree, curve.degree);
      EXPECT_NEAR(feed * to_mm, 1000.0, 0.05 * to_mm);
      EXPECT_LE(MaxDeviation(curve, read, to_mm), kReadBackToleranceMm);
    }
  }
}

TEST(SinumerikDialect, EachPieceIsClosedSoTheNextStartsANewCurve) {
  const BSplineCurve a = dialect_test::PlanarCubic();
  BSplineCurve b = dialect_test::PlanarQuadratic();
  const Eigen::Vector3d shift = a.control_points.back() - b.control_points.front();
  for (Eigen::Vector3d& p : b.control_points) p += shift;
  const std::vector<std::string> lines = WriteSinumerikBSpline({{a, 500.0}, {b, 600.0}}, GcodeFormat());
  const std::size_t first = a.control_points.size() - 1;
  ASSERT_EQ(lines.size(), first + 1 + b.control_points.size());
  EXPECT_EQ(lines[first], "G1");
  EXPECT_EQ(lines[first + 1].rfind("BSPLINE SD=2 ", 0), 0u) << lines[first + 1];
  EXPECT_NE(lines[first + 1].find("F600."), std::string::npos);
}

}  // namespace
}  // namespace tpfit
