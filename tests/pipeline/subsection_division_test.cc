#include "pipeline/subsection_division.h"

#include <gtest/gtest.h>

#include <random>

namespace tpfit {
namespace {

struct Case {
  std::vector<std::size_t> hbps;
  std::vector<double> compound;
};

Case RandomCase(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> gap(1, 140);
  std::uniform_real_distribution<double> pc(0.0, 1.0);
  Case c;
  c.hbps.push_back(0);
  for (int h = 0; h < 12; ++h) c.hbps.push_back(c.hbps.back() + gap(rng));
  c.compound.resize(c.hbps.back() + 1);
  for (double& v : c.compound) v = pc(rng);
  return c;
}

TEST(SubsectionDivision, CoversEveryPointOnceSharingBoundaries) {
  const SubsectionOptions options;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Case c = RandomCase(seed);
    const std::vector<Subsection> subs = DivideIntoSubsections(c.hbps, c.compound, options);
    ASSERT_FALSE(subs.empty());
    EXPECT_EQ(subs.front().first, 0u);
    EXPECT_EQ(subs.back().last, c.compound.size() - 1);
    std::vector<int> count(c.compound.size(), 0);
    for (std::size_t s = 0; s < subs.size(); ++s) {
      if (s > 0) {
        EXPECT_EQ(subs[s].first, subs[s - 1].last) << "shared boundary";
      }
      for (std::size_t k = subs[s].first; k <= subs[s].last; ++k) ++count[k];
    }
    // Interior points: one subsection; boundaries: exactly the two they join.
    std::vector<bool> boundary(c.compound.size(), false);
    for (std::size_t s = 0; s + 1 < subs.size(); ++s) boundary[subs[s].last] = true;
    for (std::size_t k = 0; k < count.size(); ++k) EXPECT_EQ(count[k], boundary[k] ? 2 : 1) << k;
  }
}

TEST(SubsectionDivision, SizesWithinRangeAndHardBreaksRespected) {
  SubsectionOptions options;
  options.min_points = 8;
  options.max_points = 20;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Case c = RandomCase(seed);
    const std::vector<Subsection> subs = DivideIntoSubsections(c.hbps, c.compound, options);
    std::size_t h = 0;
    for (const Subsection& s : subs) {
      EXPECT_LE(s.num_points(), 20u);
      // Below min only when the whole span between hard breaks is that short.
      const bool whole_span = s.starts_at_hbp && s.ends_at_hbp;
      if (!whole_span) {
        EXPECT_GE(s.num_points(), 8u);
      }
      if (s.starts_at_hbp) {
        EXPECT_EQ(s.first, c.hbps[h]);
      }
      if (s.ends_at_hbp) {
        EXPECT_EQ(s.last, c.hbps[++h]);
      }
    }
    EXPECT_EQ(h + 1, c.hbps.size());
  }
}

TEST(SubsectionDivision, SoftBreaksAreMinimaOfCompoundInTheirWindow) {
  const SubsectionOptions options;  // 10..30
  const std::size_t min_pts = 10, max_pts = 30;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Case c = RandomCase(seed);
    const std::vector<Subsection> subs = DivideIntoSubsections(c.hbps, c.compound, options);
    std::size_t span_end = 0;
    for (const Subsection& s : subs) {
      if (s.starts_at_hbp) {
        span_end = *std::upper_bound(c.hbps.begin(), c.hbps.end(), s.first);
      }
      if (s.ends_at_hbp) continue;
      const std::size_t lo = s.first + min_pts - 1;
      const std::size_t hi = std::min(s.first + max_pts - 1, span_end + 1 - min_pts);
      ASSERT_GE(s.last, lo);
      ASSERT_LE(s.last, hi);
      for (std::size_t k = lo; k <= hi; ++k) EXPECT_LE(c.compound[s.last], c.compound[k]);
    }
  }
}

TEST(SubsectionDivision, ShortSpansStayWhole) {
  const std::vector<double> compound(40, 0.5);
  const std::vector<Subsection> subs =
      DivideIntoSubsections({0, 4, 39}, compound, SubsectionOptions());
  ASSERT_EQ(subs.size(), 3u);  // 5 points whole; 36 points -> two pieces
  EXPECT_EQ(subs[0].num_points(), 5u);
  EXPECT_EQ(subs[1].first, 4u);
  // Equal P_c everywhere: the latest allowed cut, the one that leaves
  // min_points = 10 for the rest.
  EXPECT_EQ(subs[1].last, 30u);
  EXPECT_EQ(subs[2].num_points(), 10u);
  EXPECT_EQ(subs[2].last, 39u);
}

TEST(SubsectionOptions, RejectsRangesThatCannotBeCut) {
  SubsectionOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.max_points = 18;  // < 2 * 10 - 1
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_FALSE(why.empty());
}

}  // namespace
}  // namespace tpfit
