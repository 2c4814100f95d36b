// Corner breaks of the span method against paths whose corners are known:
// precision and recall, a double detection counting as a false positive,
// with point noise at the tolerance's scale. The paper method's HBPs on the
// same paths are printed beside them for comparison.

#include "pipeline/corner_breaks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "pipeline/hbp_identification.h"

namespace tpfit {
namespace {

constexpr double kToleranceMm = 0.01;

struct KnownPath {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::size_t> corners;  // indices of the true corners
};

// A star polygon walked with 0.2 mm steps, every point moved by noise of up
// to `noise_mm` in each axis (corners too).
KnownPath NoisyStar(double noise_mm, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-noise_mm, noise_mm);
  std::vector<Eigen::Vector3d> vertices;
  for (int k = 0; k <= 10; ++k) {
    const double r = k % 2 == 0 ? 20.0 : 9.0;
    const double a = M_PI * k / 5.0;
    vertices.emplace_back(r * std::cos(a), r * std::sin(a), 0.1 * k);
  }
  KnownPath path;
  for (std::size_t v = 0; v + 1 < vertices.size(); ++v) {
    const Eigen::Vector3d d = vertices[v + 1] - vertices[v];
    const int steps = static_cast<int>(std::ceil(d.norm() / 0.2));
    if (v > 0) path.corners.push_back(path.points.size());
    for (int s = 0; s < steps; ++s) path.points.push_back(vertices[v] + d * (double(s) / steps));
  }
  path.points.push_back(vertices.back());
  for (Eigen::Vector3d& p : path.points) p += Eigen::Vector3d(u(rng), u(rng), u(rng));
  return path;
}

// A smooth noisy sine: no corner at all.
KnownPath NoisySine(double noise_mm, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-noise_mm, noise_mm);
  KnownPath path;
  for (int i = 0; i <= 400; ++i) {
    const double x = 0.1 * i;
    path.points.emplace_back(x + u(rng), 3.0 * std::sin(x / 3.0) + u(rng), u(rng));
  }
  return path;
}

struct Score {
  int true_positives = 0, false_positives = 0, false_negatives = 0;
};

// A detection within `radius` points of a true corner matches it; a second
// detection of the same corner is a false positive. Run ends are ignored.
Score ScoreBreaks(const KnownPath& path, const std::vector<std::size_t>& found, int radius) {
  Score s;
  std::vector<char> matched(path.corners.size(), 0);
  for (std::size_t f : found) {
    if (f == 0 || f + 1 == path.points.size()) continue;
    bool hit = false;
    for (std::size_t c = 0; c < path.corners.size(); ++c) {
      if (!matched[c] && std::abs(static_cast<long>(f) - static_cast<long>(path.corners[c])) <=
                             radius) {
        matched[c] = 1;
        hit = true;
        break;
      }
    }
    hit ? ++s.true_positives : ++s.false_positives;
  }
  for (char m : matched) s.false_negatives += m ? 0 : 1;
  return s;
}

TEST(CornerBreaks, FindsEveryStarCornerOnceUnderToleranceNoise) {
  for (double noise : {0.0, 0.5 * kToleranceMm, kToleranceMm}) {
    for (unsigned seed : {1u, 2u, 3u}) {
      const KnownPath path = NoisyStar(noise, seed);
      const std::vector<std::size_t> found =
          IdentifyCornerBreaks(path.points, {}, kToleranceMm, CornerBreakOptions());
      const Score s = ScoreBreaks(path, found, 1);
      EXPECT_EQ(s.false_negatives, 0) << "noise " << noise << " seed " << seed;
      EXPECT_EQ(s.false_positives, 0) << "noise " << noise << " seed " << seed;
      EXPECT_EQ(s.true_positives, static_cast<int>(path.corners.size()));
      // The paper's HBPs on the same path, for the record.
      const HbpResult paper = IdentifyHardBreaks(path.points, {}, HbpOptions());
      const Score p = ScoreBreaks(path, paper.hbp_positions, 1);
      std::printf("noise %.3f seed %u: corners tp %d fp %d fn %d; paper HBPs tp %d fp %d fn %d\n",
                  noise, seed, s.true_positives, s.false_positives, s.false_negatives,
                  p.true_positives, p.false_positives, p.false_negatives);
    }
  }
}

TEST(CornerBreaks, NoiseAloneMakesNoCornerOnASmoothPath) {
  for (double noise : {0.5 * kToleranceMm, kToleranceMm}) {
    const KnownPath path = NoisySine(noise, 5);
    const std::vector<std::size_t> found =
        IdentifyCornerBreaks(path.points, {}, kToleranceMm, CornerBreakOptions());
    EXPECT_EQ(found.size(), 2u) << "noise " << noise;  // the run ends only
  }
}

// Short noisy rows, as a raster finish whose CAM system splits every row
// with small arcs writes them: 16 points 1.5 tolerances apart in X, Z noise
// of up to the tolerance, 22.5 tolerances a row, so the wide test's chords
// of 10 tolerances are cut short near both ends. Noise there must not make
// a corner, nor a corner found there cut the next vertex's chords short.
TEST(CornerBreaks, NoiseNearRunEndsMakesNoCornerAndBreaksDoNotCascade) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-kToleranceMm, kToleranceMm);
  int breaks = 0;
  for (int row = 0; row < 200; ++row) {
    std::vector<Eigen::Vector3d> p;
    for (int i = 0; i < 16; ++i) p.emplace_back(1.5 * kToleranceMm * i, 0.0, u(rng));
    const auto found = IdentifyCornerBreaks(p, {}, kToleranceMm, CornerBreakOptions());
    breaks += static_cast<int>(found.size()) - 2;  // beyond the run ends
  }
  EXPECT_EQ(breaks, 0);
}

TEST(CornerBreaks, ForcedBreaksAndRunEndsAreKept) {
  const KnownPath path = NoisySine(0.0, 1);
  const std::vector<std::size_t> found =
      IdentifyCornerBreaks(path.points, {100, 250}, kToleranceMm, CornerBreakOptions());
  EXPECT_EQ(found, (std::vector<std::size_t>{0, 100, 250, path.points.size() - 1}));
}

// A straight line along X with a triangular bump 3 tolerances high and 10
// wide: its apex turns by 62 degrees, but over the wide test's chords of 10
// tolerances by 33 degrees, under the 34-degree corner angle. That is a bend
// a curve rounds inside the band, not a corner: by default (the wide angle
// must reach the whole corner angle) none is found; with half the angle, as
// before, the apex was one. A true 40-degree turn is found either way.
TEST(CornerBreaks, ABumpThatTurnsLessThanTheCornerAngleOnWideChordsIsNoCorner) {
  std::vector<Eigen::Vector3d> bump;
  for (int i = -40; i <= 40; ++i) {
    const double x = 0.025 * i;
    bump.emplace_back(x, std::max(0.0, 3.0 * kToleranceMm * (1.0 - std::abs(x) / 0.05)), 0.0);
  }
  const std::size_t apex = 40;
  ASSERT_NEAR(bump[apex].y(), 0.03, 1e-12);
  CornerBreakOptions half;
  half.wide_angle_fraction = 0.5;
  EXPECT_EQ(IdentifyCornerBreaks(bump, {}, kToleranceMm, CornerBreakOptions()).size(), 2u);
  EXPECT_EQ(IdentifyCornerBreaks(bump, {}, kToleranceMm, half),
            (std::vector<std::size_t>{0, apex, bump.size() - 1}));
  std::vector<Eigen::Vector3d> turn;
  const Eigen::Vector3d d(std::cos(40.0 * M_PI / 180.0), std::sin(40.0 * M_PI / 180.0), 0.0);
  for (int i = 0; i <= 40; ++i) turn.emplace_back(0.025 * i, 0.0, 0.0);
  for (int i = 1; i <= 40; ++i) turn.push_back(turn[40] + 0.025 * i * d);
  for (const CornerBreakOptions& o : {CornerBreakOptions(), half}) {
    EXPECT_EQ(IdentifyCornerBreaks(turn, {}, kToleranceMm, o),
              (std::vector<std::size_t>{0, 40, turn.size() - 1}));
  }
}

}  // namespace
}  // namespace tpfit
