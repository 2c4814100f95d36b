#include "pipeline/hbp_identification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "tests/pipeline/hbp_test_paths.h"

namespace tpfit {
namespace {

using testing::PathWithCorners;

// A detection matches a designed corner within this many original points.
constexpr std::size_t kMatchWindowPoints = 1;
constexpr double kCleanMinPrecision = 0.9;
constexpr double kNoisyMinPrecision = 0.8;
constexpr double kNoisyMinRecall = 1.0;

bool IsFeatureSource(HbpSource s) {
  return s == HbpSource::kAbsolute || s == HbpSource::kCompound ||
         s == HbpSource::kLongOrUneven;
}

// Feature hard breaks (corners; not run ends or long-line points), as
// original indices.
std::vector<std::size_t> DetectedCorners(const HbpResult& r) {
  std::vector<std::size_t> out;
  for (std::size_t pos : r.hbp_positions) {
    if (IsFeatureSource(r.tags[pos].source)) out.push_back(r.reduced_indices[pos]);
  }
  return out;
}

struct Score {
  double precision = 1.0;
  double recall = 1.0;
  std::size_t detected = 0;
};

Score ScoreCorners(const std::string& name, const PathWithCorners& path,
                   const HbpOptions& options = HbpOptions()) {
  const HbpResult r = IdentifyHardBreaks(path.points, {}, options);
  const std::vector<std::size_t> found = DetectedCorners(r);
  auto near = [](std::size_t a, std::size_t b) {
    return (a > b ? a - b : b - a) <= kMatchWindowPoints;
  };
  std::size_t true_pos = 0, hit = 0;
  for (std::size_t f : found) {
    for (std::size_t c : path.corners) {
      if (near(f, c)) { ++true_pos; break; }
    }
  }
  for (std::size_t c : path.corners) {
    for (std::size_t f : found) {
      if (near(f, c)) { ++hit; break; }
    }
  }
  Score s;
  s.detected = found.size();
  s.precision = found.empty() ? 1.0 : double(true_pos) / found.size();
  s.recall = path.corners.empty() ? 1.0 : double(hit) / path.corners.size();
  std::printf("[ corners  ] %-28s points %zu corners %zu detected %zu precision %.3f recall %.3f\n",
              name.c_str(), path.points.size(), path.corners.size(), found.size(), s.precision,
              s.recall);
  return s;
}

std::vector<Eigen::Vector3d> Zigzag() {
  // Turning angles 0.3, 0.5, 0.8, 1.6, 2.4 rad between 10 mm edges.
  std::vector<Eigen::Vector3d> v = {Eigen::Vector3d::Zero()};
  double heading = 0.0;
  for (double turn : {0.0, 0.3, 0.5, 0.8, 1.6, 2.4}) {
    heading += turn;
    v.push_back(v.back() + 10.0 * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0));
  }
  return v;
}

PathWithCorners DesignedCurve() {
  // Radius 20 mm arc-like curve, 0.25 mm steps, corners of 0.4 rad (below
  // abs_angle_rad: found through P_c) and 1.0 rad.
  return testing::CurveWithTurns(0.05, 0.25, 60.0, {20.0, 40.0}, {0.4, 1.0});
}

TEST(HbpIdentification, FindsPolygonCornersExactly) {
  const PathWithCorners square = testing::SampledPolygon(
      {{0, 0, 0}, {40, 0, 0}, {40, 40, 0}, {0, 40, 0}, {0, 0, 0}}, 0.5);
  Score s = ScoreCorners("square", square);
  EXPECT_EQ(s.recall, 1.0);
  EXPECT_GE(s.precision, kCleanMinPrecision);
  // Short edges (no long lines): every turn must come from the angle tags.
  const PathWithCorners zig = testing::SampledPolygon(Zigzag(), 0.5);
  HbpOptions no_long_lines;
  no_long_lines.long_line_mm = 1e6;
  s = ScoreCorners("zigzag 0.3..2.4 rad", zig, no_long_lines);
  EXPECT_EQ(s.recall, 1.0);
  EXPECT_GE(s.precision, kCleanMinPrecision);
}

TEST(HbpIdentification, FindsDesignedCornersOnSmoothCurve) {
  const Score s = ScoreCorners("curve with 2 corners", DesignedCurve());
  EXPECT_EQ(s.recall, 1.0);
  EXPECT_GE(s.precision, kCleanMinPrecision);
}

TEST(HbpIdentification, FindsCornersUnderSeededNoise) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    PathWithCorners curve = DesignedCurve();
    testing::AddNoise(0.002, seed, &curve.points);
    const Score s = ScoreCorners("noisy curve s=" + std::to_string(seed), curve);
    EXPECT_GE(s.recall, kNoisyMinRecall);
    EXPECT_GE(s.precision, kNoisyMinPrecision);
    PathWithCorners zig = testing::SampledPolygon(Zigzag(), 0.5);
    testing::AddNoise(0.002, seed, &zig.points);
    HbpOptions no_long_lines;
    no_long_lines.long_line_mm = 1e6;
    const Score z = ScoreCorners("noisy zigzag s=" + std::to_string(seed), zig, no_long_lines);
    EXPECT_GE(z.recall, kNoisyMinRecall);
    EXPECT_GE(z.precision, kNoisyMinPrecision);
  }
}

TEST(HbpIdentification, NoCornerOnRoundedRectangleCircleOrHelix) {
  EXPECT_EQ(ScoreCorners("rounded rectangle", testing::RoundedRectangle(40, 20, 3, 0.2)).detected,
            0u);
  // 1 deg steps (all parallel) and 5 deg steps (all candidates: the refined
  // arc angle is ~0, so none may become a break).
  EXPECT_EQ(ScoreCorners("circle 1 deg", testing::Helix(10, 0, M_PI / 180, 360)).detected, 0u);
  EXPECT_EQ(ScoreCorners("circle 5 deg", testing::Helix(10, 0, 5 * M_PI / 180, 72)).detected, 0u);
  EXPECT_EQ(ScoreCorners("helix 3 deg", testing::Helix(10, 2, 3 * M_PI / 180, 360)).detected, 0u);
}

TEST(HbpIdentification, EveryOriginalPointIsTraceable) {
  PathWithCorners curve = DesignedCurve();
  // Duplicate every fifth point: reduction must merge them.
  std::vector<Eigen::Vector3d> pts;
  for (std::size_t i = 0; i < curve.points.size(); ++i) {
    pts.push_back(curve.points[i]);
    if (i % 5 == 0) pts.push_back(curve.points[i] + Eigen::Vector3d(1e-4, 0, 0));
  }
  const HbpResult r = IdentifyHardBreaks(pts, {}, HbpOptions());
  EXPECT_EQ(r.reduced_indices.size(), curve.points.size());
  ASSERT_EQ(r.original_to_reduced.size(), pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const std::size_t j = r.original_to_reduced[k];
    EXPECT_LE(r.reduced_indices[j], k);
    if (j + 1 < r.reduced_indices.size()) {
      EXPECT_LT(k, r.reduced_indices[j + 1]);
    }
  }
  for (std::size_t pos = 0; pos < r.hbp_positions.size(); ++pos) {
    EXPECT_EQ(r.hbp_indices[pos], r.reduced_indices[r.hbp_positions[pos]]);
  }
}

TEST(HbpIdentification, RunEndsAndFeedChangesAreHardBreaks) {
  const PathWithCorners line = testing::Helix(50, 0, 0.002, 200);  // nearly straight arc
  std::vector<double> feed(line.points.size() - 1, 1000.0);
  for (std::size_t k = 120; k < feed.size(); ++k) feed[k] = 500.0;  // point 120 changes
  const HbpResult r = IdentifyHardBreaks(line.points, feed, HbpOptions());
  std::set<std::size_t> hbps(r.hbp_indices.begin(), r.hbp_indices.end());
  EXPECT_TRUE(hbps.count(0));
  EXPECT_TRUE(hbps.count(line.points.size() - 1));
  ASSERT_TRUE(hbps.count(120));
  EXPECT_EQ(r.tags[r.original_to_reduced[120]].source, HbpSource::kFeedChange);
}

TEST(HbpIdentification, LongLinePointsAreHardBreaksButNotArcPoints) {
  // 20 mm line sampled at 1 mm, then a radius 5 mm quarter arc at 3 deg.
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k <= 20; ++k) pts.emplace_back(k - 20.0, 0, 0);
  for (int k = 1; k <= 30; ++k) {
    const double a = -M_PI / 2 + k * M_PI / 60;
    pts.emplace_back(5 * std::cos(a), 5 + 5 * std::sin(a), 0);
  }
  const HbpResult r = IdentifyHardBreaks(pts, {}, HbpOptions());
  for (int k = 1; k <= 20; ++k) {
    EXPECT_TRUE(r.tags[k].is_long_dis) << k;
    EXPECT_NE(r.tags[k].source, HbpSource::kNone) << k;
  }
  for (int k = 22; k + 1 < static_cast<int>(pts.size()); ++k) {
    EXPECT_EQ(r.tags[k].source, HbpSource::kNone) << k;
  }
}

TEST(HbpIdentification, CompoundParameterFollowsEquationOne) {
  // A single 0.3 rad turn with segment lengths 1 and 3 (ratio 3: B = +1)
  // and a 0.3 rad turn with equal lengths (B = -1); polyline triples are
  // too short for arcs at the ends, so the chord fallback gives theta.
  const std::vector<Eigen::Vector3d> pts = {
      {0, 0, 0}, {1, 0, 0}, {1 + 3 * std::cos(0.3), 3 * std::sin(0.3), 0}};
  const HbpResult r = IdentifyHardBreaks(pts, {}, HbpOptions());
  constexpr double kTol = 1e-12;
  EXPECT_NEAR(r.turn_angle_rad[1], 0.3, kTol);
  EXPECT_NEAR(r.compound[1], 2.0 * 0.09, kTol);
  EXPECT_NEAR(r.compound_threshold, 2.0 * 0.09, kTol);  // sqrt(mean * max), one point
  const std::vector<Eigen::Vector3d> even = {
      {0, 0, 0}, {1, 0, 0}, {1 + std::cos(0.3), std::sin(0.3), 0}};
  EXPECT_NEAR(IdentifyHardBreaks(even, {}, HbpOptions()).compound[1], 0.5 * 0.09, kTol);
}

}  // namespace
}  // namespace tpfit
