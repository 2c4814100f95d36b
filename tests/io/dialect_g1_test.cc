#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/dialects/g1_dialect.h"
#include "tests/io/dialect_test_support.h"

namespace tpfit {
namespace {

using dialect_test::DenseSamples;
using dialect_test::ParseWords;
using dialect_test::PointPolylineDistance;
using dialect_test::Words;

constexpr int kDenseSamplesPerCurve = 100000;
// Six decimals make printing negligible next to the chord tolerances.
constexpr int kFineDecimals = 6;
constexpr double kFinePrintSlackMm = 1e-6;

std::vector<BSplineCurve> TestCurves() {
  return {dialect_test::PlanarCubic(), dialect_test::SpatialCubic(),
          dialect_test::PlanarQuadratic()};
}

// The points of G1 lines (in the text's units).
std::vector<Eigen::Vector3d> LinePoints(const std::vector<std::string>& lines) {
  std::vector<Eigen::Vector3d> points;
  for (const std::string& line : lines) {
    const Words w = ParseWords(line);
    EXPECT_EQ(w.Get("G"), 1.0) << line;
    points.emplace_back(w.Get("X"), w.Get("Y"), w.Get("Z"));
  }
  return points;
}

GcodeFormat FineFormat() {
  GcodeFormat f;
  f.coordinate_decimals = kFineDecimals;
  return f;
}

TEST(G1Dialect, EveryEmittedPointLiesOnTheCurve) {
  G1DialectOptions options;
  for (const BSplineCurve& curve : TestCurves()) {
    const std::vector<double> cuts = G1CutParameters(curve, options);
    const std::vector<std::string> lines =
        WriteG1Dialect({{curve, 1000.0}}, options, FineFormat());
    const std::vector<Eigen::Vector3d> points = LinePoints(lines);
    ASSERT_EQ(points.size() + 1, cuts.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
      EXPECT_LE((points[k] - curve.Evaluate(cuts[k + 1])).norm(), kFinePrintSlackMm) << k;
    }
  }
}

TEST(G1Dialect, CurveStaysWithinChordToleranceOfThePolyline) {
  for (const double tolerance_mm : {0.001, 0.005}) {
    G1DialectOptions options;
    options.chord_tolerance_mm = tolerance_mm;
    for (const BSplineCurve& curve : TestCurves()) {
      std::vector<Eigen::Vector3d> polyline = {curve.control_points.front()};
      const std::vector<Eigen::Vector3d> printed =
          LinePoints(WriteG1Dialect({{curve, 1000.0}}, options, FineFormat()));
      polyline.insert(polyline.end(), printed.begin(), printed.end());
      double worst = 0.0;
      for (const Eigen::Vector3d& p : DenseSamples(curve, kDenseSamplesPerCurve)) {
        worst = std::max(worst, PointPolylineDistance(p, polyline));
      }
      EXPECT_LE(worst, tolerance_mm + kFinePrintSlackMm) << "tolerance " << tolerance_mm;
      // Not wastefully fine either: the bound-driven cut uses a good part of
      // the band (a writer that emits every 1e-4 of parameter would fail).
      EXPECT_GE(worst, 0.2 * tolerance_mm) << "tolerance " << tolerance_mm;
    }
  }
}

TEST(G1Dialect, LastPointIsTheCurveEndAndFirstLineCarriesTheFeed) {
  const BSplineCurve a = dialect_test::PlanarCubic();
  BSplineCurve b = dialect_test::SpatialCubic();
  // Piece b starts where a ends.
  const Eigen::Vector3d shift = a.control_points.back() - b.control_points.front();
  for (Eigen::Vector3d& p : b.control_points) p += shift;
  GcodeFormat format;  // 4 decimals, mm
  const std::vector<std::string> lines =
      WriteG1Dialect({{a, 1200.0}, {b, 1200.0}}, G1DialectOptions(), format);
  const std::size_t na = G1CutParameters(a, G1DialectOptions()).size() - 1;
  ASSERT_GT(lines.size(), na);
  int feeds = 0;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const Words w = ParseWords(lines[k]);
    if (w.Has("F")) {
      ++feeds;
      EXPECT_EQ(w.Get("F"), 1200.0);
      EXPECT_TRUE(k == 0 || k == na) << "F on line " << k;
    }
  }
  EXPECT_EQ(feeds, 2);  // first line of each piece, even when the feed is unchanged
  for (const auto& [line, end] : {std::make_pair(lines[na - 1], a.control_points.back()),
                                  std::make_pair(lines.back(), b.control_points.back())}) {
    std::string expected = "G1";
    format.AppendXyz(end, &expected);
    EXPECT_EQ(line.substr(0, expected.size()), expected);
  }
}

TEST(G1Dialect, InchOutputIsTheMillimetreValueOver25_4) {
  const BSplineCurve curve = dialect_test::SpatialCubic();
  GcodeFormat mm = FineFormat();
  GcodeFormat inch = FineFormat();
  inch.units = LengthUnits::kInch;
  inch.feed_decimals = 4;
  const std::vector<std::string> a = WriteG1Dialect({{curve, 1500.0}}, G1DialectOptions(), mm);
  const std::vector<std::string> b = WriteG1Dialect({{curve, 1500.0}}, G1DialectOptions(), inch);
  ASSERT_EQ(a.size(), b.size());
  constexpr double kHalfUnit = 0.5e-6 * (1 + 1e-9);
  for (std::size_t k = 0; k < a.size(); ++k) {
    const Words wa = ParseWords(a[k]), wb = ParseWords(b[k]);
    for (const char* axis : {"X", "Y", "Z"}) {
      EXPECT_NEAR(wb.Get(axis), wa.Get(axis) / kMillimetresPerInch, 2 * kHalfUnit) << a[k];
    }
  }
  EXPECT_NEAR(ParseWords(b[0]).Get("F"), 1500.0 / kMillimetresPerInch, 0.5e-4);
}

TEST(G1Dialect, MaxSegmentLengthSplitsLongChords) {
  BSplineCurve line;  // a straight cubic, 100 mm, non-uniform speed
  line.degree = 3;
  line.knots = {0, 0, 0, 0, 1, 1, 1, 1};
  line.control_points = {{0, 0, 0}, {5, 0, 0}, {60, 0, 0}, {100, 0, 0}};
  G1DialectOptions options;
  EXPECT_EQ(G1CutParameters(line, options).size(), 2u);  // straight: one chord
  options.max_segment_length_mm = 2.0;
  const std::vector<double> cuts = G1CutParameters(line, options);
  EXPECT_GE(cuts.size(), 51u);
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    EXPECT_LE((line.Evaluate(cuts[k + 1]) - line.Evaluate(cuts[k])).norm(), 2.0 + 1e-12);
    EXPECT_LT(cuts[k], cuts[k + 1]);
  }
}

TEST(G1Dialect, CutsIncludeEveryBreakpoint) {
  const BSplineCurve curve = dialect_test::SpatialCubic();
  const std::vector<double> cuts = G1CutParameters(curve, G1DialectOptions());
  for (const double b : curve.Breakpoints()) {
    EXPECT_TRUE(std::find(cuts.begin(), cuts.end(), b) != cuts.end()) << b;
  }
  EXPECT_EQ(cuts.front(), curve.StartParameter());
  EXPECT_EQ(cuts.back(), curve.EndParameter());
}

TEST(G1Dialect, OptionsRejectNonPositiveTolerance) {
  G1DialectOptions options;
  std::string why;
  EXPECT_TRUE(options.IsValid(&why));
  options.chord_tolerance_mm = 0.0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("chord_tolerance_mm"), std::string::npos);
  options.chord_tolerance_mm = 0.001;
  options.max_segment_length_mm = -1.0;
  EXPECT_FALSE(options.IsValid(&why));
}

}  // namespace
}  // namespace tpfit
