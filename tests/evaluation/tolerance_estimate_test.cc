#include "evaluation/tolerance_estimate.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tpfit {
namespace {

// A circle of radius R cut into chords whose sagitta is exactly e, as a CAM
// system with chordal tolerance e would: the estimate must recover e.
ToolPath ChordedCircle(double radius_mm, double chord_error_mm) {
  const double half_angle = std::acos(1.0 - chord_error_mm / radius_mm);
  const int n = static_cast<int>(std::floor(M_PI / half_angle));
  G1Run run;
  for (int i = 0; i <= n; ++i) {
    const double t = 2.0 * half_angle * i;
    run.points_mm.emplace_back(radius_mm * std::cos(t), radius_mm * std::sin(t), 0.0);
  }
  run.feed_mm_per_min.assign(run.points_mm.size() - 1, 1000.0);
  ToolPath path;
  path.runs.push_back(run);
  return path;
}

TEST(ToleranceEstimate, RecoversTheChordErrorOfAChordedCircle) {
  for (double e : {0.001, 0.005, 0.02}) {
    const ToleranceEstimate est = EstimateToleranceFromG01(ChordedCircle(25.0, e));
    EXPECT_GT(est.vertices_used, 10u);
    EXPECT_NEAR(est.estimated_tolerance_mm, e, 0.02 * e) << e;
    // Two-sided band: twice the CAM tolerance leaves room to smooth.
    EXPECT_DOUBLE_EQ(est.suggested_fit_tolerance_mm, 2.0 * est.estimated_tolerance_mm);
  }
}

TEST(ToleranceEstimate, CornersAndStraightLinesDoNotCount) {
  ToolPath path;
  G1Run square;
  square.points_mm = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}, {0, 0, 0}};
  path.runs.push_back(square);
  EXPECT_EQ(EstimateToleranceFromG01(path).vertices_used, 0u);
  G1Run line;
  for (int i = 0; i < 10; ++i) line.points_mm.emplace_back(i, 0, 0);
  path.runs = {line};
  const ToleranceEstimate est = EstimateToleranceFromG01(path);
  EXPECT_EQ(est.vertices_used, 8u);
  EXPECT_EQ(est.estimated_tolerance_mm, 0.0);
}

}  // namespace
}  // namespace tpfit
