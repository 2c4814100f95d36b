// The dialect dispatcher (spline_dialect.h) and the JSON spline output.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "io/dialects/spline_dialect.h"
#include "io/dialects/spline_json.h"
#include "tests/io/dialect_test_support.h"

namespace tpfit {
namespace {

// The numbers of the JSON array that follows `"key":` at or after `from`.
std::vector<double> ArrayAfter(const std::string& json, const std::string& key, std::size_t from) {
  std::size_t at = json.find("\"" + key + "\":", from);
  EXPECT_NE(at, std::string::npos) << key;
  std::vector<double> out;
  if (at == std::string::npos) return out;
  at = json.find('[', at) + 1;
  const char* p = json.c_str() + at;
  while (*p != ']') {
    char* end = nullptr;
    out.push_back(std::strtod(p, &end));
    EXPECT_NE(end, p) << "not a number at " << (p - json.c_str());
    p = end;
    while (*p == ',' || *p == ' ') ++p;
  }
  return out;
}

// fanuc: the NURBS group between G05.1 Q1 and G05.1 Q0 by default, after
// the restoring G1; the option off writes G06.2 alone.
TEST(SplineDialect, FanucGroupIsInAiContourModeUnlessTurnedOff) {
  const std::vector<SplinePiece> pieces = {{dialect_test::SpatialCubic(), 1000.0},
                                           {dialect_test::PlanarCubic(), 1000.0}};
  SplineDialectOptions options;
  options.dialect = SplineDialect::kFanuc;
  std::vector<std::string> on, off;
  ASSERT_TRUE(WriteSplineDialect(pieces, options, &on).ok());
  options.fanuc_ai_contour = false;
  ASSERT_TRUE(WriteSplineDialect(pieces, options, &off).ok());
  ASSERT_EQ(on.size(), off.size() + 2);
  EXPECT_EQ(on.front(), "G05.1 Q1");
  EXPECT_EQ(on.back(), "G05.1 Q0");
  EXPECT_EQ(on[on.size() - 2], "G1");
  EXPECT_EQ(std::vector<std::string>(on.begin() + 1, on.end() - 1), off);
  EXPECT_EQ(off.front().rfind("G06.2 ", 0), 0u);
  std::size_t modes = 0;
  for (const std::string& line : on) modes += line.rfind("G05.1", 0) == 0;
  EXPECT_EQ(modes, 2u);  // once a group, not once a piece
}

TEST(SplineDialect, NamesParseBackAndUnknownNamesFail) {
  for (const SplineDialect d : {SplineDialect::kG1, SplineDialect::kSinumerik,
                                SplineDialect::kSinumerikPoly, SplineDialect::kFanuc,
                                SplineDialect::kLinuxCnc}) {
    SplineDialect parsed = SplineDialect::kG1;
    ASSERT_TRUE(ParseSplineDialect(SplineDialectName(d), &parsed).ok()) << SplineDialectName(d);
    EXPECT_EQ(parsed, d);
  }
  SplineDialect parsed;
  const Status bad = ParseSplineDialect("heidenhain", &parsed);
  EXPECT_EQ(bad.code(), StatusCode::kInvalidInput);
  EXPECT_NE(bad.message().find("heidenhain"), std::string::npos);
  EXPECT_EQ(SplineDialectOptions().dialect, SplineDialect::kG1);  // the default
}

TEST(SplineDialect, EachDialectWritesItsOwnSyntax) {
  const std::vector<SplinePiece> pieces = {{dialect_test::PlanarCubic(), 1000.0}};
  const std::vector<std::pair<SplineDialect, std::string>> expected = {
      {SplineDialect::kG1, "G1 X"},
      {SplineDialect::kSinumerik, "BSPLINE SD=3 X"},
      {SplineDialect::kSinumerikPoly, "POLY PO[X]=("},
      {SplineDialect::kFanuc, "G06.2 P4 K0. X0. Y0. Z-1.5 R1. F1000."},
      {SplineDialect::kLinuxCnc, "G5.2 X4. Y9. P1 L4 F1000."}};
  for (const auto& [dialect, start] : expected) {
    SplineDialectOptions options;
    options.dialect = dialect;
    options.fanuc_ai_contour = false;  // its own test below
    std::vector<std::string> lines = {"(kept)"};
    ASSERT_TRUE(WriteSplineDialect(pieces, options, &lines).ok()) << SplineDialectName(dialect);
    ASSERT_GE(lines.size(), 3u);
    EXPECT_EQ(lines[0], "(kept)");  // appends
    EXPECT_EQ(lines[1].rfind(start, 0), 0u) << SplineDialectName(dialect) << ": " << lines[1];
  }
}

TEST(SplineDialect, InvalidPiecesAndOptionsAreReported) {
  SplineDialectOptions options;
  std::vector<std::string> lines;
  Status s = WriteSplineDialect({{dialect_test::PlanarCubic(), 0.0}}, options, &lines);
  EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
  EXPECT_NE(s.message().find("piece 0"), std::string::npos) << s.message();

  BSplineCurve linear;
  linear.degree = 1;
  linear.knots = {0, 0, 1, 1};
  linear.control_points = {{0, 0, 0}, {1, 0, 0}};
  for (const SplineDialect d : {SplineDialect::kSinumerik, SplineDialect::kSinumerikPoly}) {
    options.dialect = d;
    s = WriteSplineDialect({{linear, 100.0}}, options, &lines);
    EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
    EXPECT_NE(s.message().find("degree 2 or 3"), std::string::npos) << s.message();
  }

  options.dialect = SplineDialect::kG1;
  options.format.coordinate_decimals = 40;
  s = WriteSplineDialect({{linear, 100.0}}, options, &lines);
  EXPECT_NE(s.message().find("coordinate_decimals"), std::string::npos) << s.message();
  EXPECT_TRUE(lines.empty());
}

TEST(SplineJson, RoundTripsKnotsControlPointsFeedAndSource) {
  const BSplineCurve a = dialect_test::SpatialCubic();
  const BSplineCurve b = dialect_test::PlanarQuadratic();
  const std::string json =
      SplinePiecesToJson({{a, 1234.5}, {b, 99.0}}, {{3, 77}, {78, 140}}, LengthUnits::kInch);
  EXPECT_NE(json.find("\"program_units\":\"inch\""), std::string::npos) << json.substr(0, 200);
  EXPECT_NE(json.find("\"length_units\":\"mm\""), std::string::npos);
  const std::size_t second = json.find("\"source_first_block\":78");
  ASSERT_NE(second, std::string::npos);
  EXPECT_NE(json.find("\"source_last_block\":77"), std::string::npos);
  EXPECT_NE(json.find("\"feed_mm_per_min\":1234.5"), std::string::npos);
  EXPECT_NE(json.find("\"degree\":2", second), std::string::npos);
  EXPECT_EQ(ArrayAfter(json, "knots", 0), a.knots);  // exact: 17 significant digits
  EXPECT_EQ(ArrayAfter(json, "knots", second), b.knots);
  // The first control point of piece b: "control_points":[[x,y,z],...
  const std::size_t cp = json.find("\"control_points\":[[", second);
  ASSERT_NE(cp, std::string::npos);
  std::vector<double> p;
  const char* c = json.c_str() + cp + std::string("\"control_points\":[[").size();
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    p.push_back(std::strtod(c, &end));
    ASSERT_NE(end, c);
    c = end + 1;
  }
  EXPECT_EQ(p, (std::vector<double>{b.control_points[0].x(), b.control_points[0].y(),
                                    b.control_points[0].z()}));
}

}  // namespace
}  // namespace tpfit
