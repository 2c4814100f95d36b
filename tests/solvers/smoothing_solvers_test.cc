#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "solvers/smoothing_problem.h"

namespace tpfit {
namespace {

constexpr double kAgreementRelative = 1e-6;     // AL/penalty vs exact, / RMS spread radius
constexpr double kAlConstraintRelative = 1e-8;  // |g| / C after AL
constexpr double kExactConstraintRelative = 1e-12;
constexpr double kKktRelative = 1e-9;
constexpr double kIdentityTol = 1e-9;  // mm

// A noisy arc of radius 15 mm with `n` points, seeded Gaussian noise.
SmoothingPoints NoisySubsection(int n, std::uint64_t seed, double sigma_mm = 0.05) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_mm);
  std::uniform_real_distribution<double> start(0.0, 6.0);
  const double a0 = start(rng);
  SmoothingPoints p;
  for (int i = 0; i < n; ++i) {
    const double a = a0 + 0.04 * i;
    p.emplace_back(15 * std::cos(a) + noise(rng), 15 * std::sin(a) + noise(rng),
                   0.02 * i + noise(rng));
  }
  return p;
}

double RmsRadius(const SmoothingPoints& p) {
  return std::sqrt(SpreadAbout(p, Centroid(p)) / p.size());
}

double MaxDeviation(const SmoothingPoints& a, const SmoothingPoints& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

double Stretch(const SmoothingPoints& x) {
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) s += (x[i + 1] - x[i]).squaredNorm();
  return s;
}

SmoothingOptions WithMethod(SmoothingMethod m, double mu = 0.8) {
  SmoothingOptions o;
  o.method = m;
  o.mu = mu;
  return o;
}

const SmoothingMethod kAllMethods[] = {SmoothingMethod::kExact, SmoothingMethod::kPenalty,
                                       SmoothingMethod::kAugmentedLagrangian};

TEST(PointSmoothing, ConvexFormAtMuOneReturnsTheInput) {
  const SmoothingPoints p = NoisySubsection(20, 7);
  for (SmoothingMethod m : kAllMethods) {
    const SmoothingResult r = SmoothPoints(p, WithMethod(m, 1.0));
    EXPECT_TRUE(r.report.usable) << SmoothingMethodName(m);
    EXPECT_LT(MaxDeviation(r.points, p), kIdentityTol) << SmoothingMethodName(m);
  }
}

TEST(PointSmoothing, EndPointsStayFixed) {
  const SmoothingPoints p = NoisySubsection(17, 3);
  for (SmoothingMethod m : kAllMethods) {
    const SmoothingResult r = SmoothPoints(p, WithMethod(m, 0.3));
    EXPECT_EQ(r.points.front(), p.front());
    EXPECT_EQ(r.points.back(), p.back());
  }
}

TEST(PointSmoothing, MuZeroWithoutConstraintGivesTheEvenlySpacedChord) {
  const SmoothingPoints p = NoisySubsection(15, 11);
  for (SmoothingMethod m : kAllMethods) {
    SmoothingOptions o = WithMethod(m, 0.0);
    o.constrain_spread = false;
    const SmoothingResult r = SmoothPoints(p, o);
    const std::size_t n = p.size() - 1;
    for (std::size_t i = 0; i <= n; ++i) {
      const Eigen::Vector3d chord = p[0] + (p[n] - p[0]) * (double(i) / n);
      EXPECT_LT((r.points[i] - chord).norm(), 1e-7) << SmoothingMethodName(m) << " i=" << i;
    }
  }
}

// Largest distance of the points from the line through the end points.
double MaxOffChord(const SmoothingPoints& x) {
  const Eigen::Vector3d d = (x.back() - x.front()).normalized();
  double off = 0.0;
  for (const Eigen::Vector3d& q : x) {
    const Eigen::Vector3d v = q - x.front();
    off = std::max(off, (v - v.dot(d) * d).norm());
  }
  return off;
}

// Upper bound on the spread about P_m of n+1 points on the chord segment:
// the distance to P_m is largest at an end of the segment (convexity).
double ChordSpreadBound(const SmoothingPoints& p) {
  const Eigen::Vector3d pm = Centroid(p);
  return p.size() * std::max((p.front() - pm).squaredNorm(), (p.back() - pm).squaredNorm());
}

TEST(PointSmoothing, MuToZeroWithConstraintStretchesMonotonically) {
  // What holds with the constraint active as mu -> 0: the constraint stays
  // met, the stretch energy does not grow as mu decreases (each solution
  // minimises (1 - mu) S + mu H over the same feasible set), and the
  // solutions converge to the mu = 0 one.
  const SmoothingPoints p = NoisySubsection(25, 5);
  double previous_stretch = Stretch(p);
  SmoothingPoints previous;
  for (double mu : {0.9, 0.5, 0.1, 0.01, 1e-3, 1e-4, 0.0}) {
    const SmoothingResult r = SmoothPoints(p, WithMethod(SmoothingMethod::kExact, mu));
    EXPECT_LT(r.report.constraint_violation, kExactConstraintRelative) << mu;
    const double s = Stretch(r.points);
    EXPECT_LE(s, previous_stretch * (1 + 1e-12)) << mu;
    previous_stretch = s;
    if (mu == 0.0) {
      EXPECT_LT(MaxDeviation(r.points, previous), 1e-2 * RmsRadius(p));
    }
    previous = r.points;
  }
}

TEST(PointSmoothing, MuZeroNearlyStraightensWhenTheChordCanHoldTheSpread) {
  // A shallow arc: C is below the largest spread points on the chord can
  // have, so at mu = 0 the points come nearly onto the chord (measured: the
  // off-chord distance drops 1.74 -> 0.06 mm), spaced so as to keep C.
  const SmoothingPoints p = NoisySubsection(25, 5);
  ASSERT_LT(SpreadAbout(p, Centroid(p)), ChordSpreadBound(p));
  const SmoothingResult r = SmoothPoints(p, WithMethod(SmoothingMethod::kExact, 0.0));
  const std::size_t n = p.size() - 1;
  double from_even = 0.0;
  for (std::size_t i = 0; i <= n; ++i) {
    from_even = std::max(from_even,
                         (r.points[i] - (p[0] + (p[n] - p[0]) * (double(i) / n))).norm());
  }
  std::printf("[ mu=0     ] arc: off-chord input %.3f mm result %.3f mm; from even spacing %.3f mm\n",
              MaxOffChord(p), MaxOffChord(r.points), from_even);
  EXPECT_LT(MaxOffChord(r.points), 0.1 * MaxOffChord(p));
  EXPECT_LT(r.report.constraint_violation, kExactConstraintRelative);
}

TEST(PointSmoothing, MuZeroCannotReachTheChordWhenTheSpreadExceedsIt) {
  // A figure eight whose ends lie next to its centroid: no point set on the
  // short chord has spread C, so the points must stay off it.
  SmoothingPoints p;
  for (int i = 0; i <= 40; ++i) {
    const double t = 0.05 + (2 * M_PI - 0.1) * i / 40.0;
    p.emplace_back(10.0 * std::sin(t), 3.0 * std::sin(2 * t), 0.0);
  }
  ASSERT_GT(SpreadAbout(p, Centroid(p)), ChordSpreadBound(p));
  for (SmoothingMethod m : kAllMethods) {
    const SmoothingResult r = SmoothPoints(p, WithMethod(m, 0.0));
    EXPECT_LT(r.report.constraint_violation, kAlConstraintRelative) << SmoothingMethodName(m);
    EXPECT_GT(MaxOffChord(r.points), 0.1 * RmsRadius(p)) << SmoothingMethodName(m);
  }
}

TEST(PointSmoothing, ExactSolutionSatisfiesKktAndBeatsFeasibleNeighbours) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const SmoothingPoints p = NoisySubsection(12 + 3 * seed, seed);
    const SmoothingOptions o = WithMethod(SmoothingMethod::kExact, 0.6);
    const SmoothingResult r = SmoothPoints(p, o);
    ASSERT_TRUE(r.report.usable);
    const double ws = o.StretchWeight(), wp = o.ShapeWeight(), lambda = r.report.multiplier;
    const Eigen::Vector3d pm = Centroid(p);
    double worst = 0.0;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      const Eigen::Vector3d& x = r.points[i];
      const Eigen::Vector3d grad = 2 * ws * (2 * x - r.points[i - 1] - r.points[i + 1]) +
                                   2 * wp * (x - p[i]) + 2 * lambda * (x - pm);
      worst = std::max(worst, grad.norm());
    }
    EXPECT_LT(worst, kKktRelative * RmsRadius(p));
    // Feasible neighbours: perturb the interior, rescale it onto the sphere.
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> d(0.0, 0.01);
    const double c_int = SpreadAbout(p, pm) - (p.front() - pm).squaredNorm() -
                         (p.back() - pm).squaredNorm();
    for (int trial = 0; trial < 200; ++trial) {
      SmoothingPoints q = r.points;
      double spread = 0.0;
      for (std::size_t i = 1; i + 1 < q.size(); ++i) {
        q[i] += Eigen::Vector3d(d(rng), d(rng), d(rng));
        spread += (q[i] - pm).squaredNorm();
      }
      for (std::size_t i = 1; i + 1 < q.size(); ++i) {
        q[i] = pm + (q[i] - pm) * std::sqrt(c_int / spread);
      }
      EXPECT_GE(SmoothingObjective(q, p, ws, wp), r.report.objective * (1 - 1e-12));
    }
  }
}

TEST(PointSmoothing, AugmentedLagrangianAndPenaltyAgreeWithExact) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const SmoothingPoints p = NoisySubsection(10 + 2 * seed, 100 + seed);
    for (double mu : {0.8, 0.5}) {
      const SmoothingResult exact = SmoothPoints(p, WithMethod(SmoothingMethod::kExact, mu));
      const SmoothingResult al =
          SmoothPoints(p, WithMethod(SmoothingMethod::kAugmentedLagrangian, mu));
      const SmoothingResult pen = SmoothPoints(p, WithMethod(SmoothingMethod::kPenalty, mu));
      const double scale = RmsRadius(p);
      const double al_dev = MaxDeviation(al.points, exact.points) / scale;
      const double pen_dev = MaxDeviation(pen.points, exact.points) / scale;
      std::printf(
          "[ agree    ] seed %2llu mu %.1f n %zu: AL dev %.2e |g|/C %.1e outer %d inner %d "
          "%.2f ms | penalty dev %.2e |g|/C %.1e outer %d %.2f ms | exact %d steps %.3f ms\n",
          static_cast<unsigned long long>(seed), mu, p.size(), al_dev,
          al.report.constraint_violation, al.report.iterations, al.report.inner_iterations,
          1e3 * al.report.time_s, pen_dev, pen.report.constraint_violation,
          pen.report.iterations, 1e3 * pen.report.time_s, exact.report.iterations,
          1e3 * exact.report.time_s);
      EXPECT_TRUE(al.report.usable);
      EXPECT_TRUE(pen.report.usable);
      EXPECT_LT(al_dev, kAgreementRelative);
      EXPECT_LT(pen_dev, kAgreementRelative);
      EXPECT_LT(al.report.constraint_violation, kAlConstraintRelative);
      EXPECT_LT(exact.report.constraint_violation, kExactConstraintRelative);
      EXPECT_NEAR(al.report.objective, exact.report.objective,
                  kAgreementRelative * exact.report.objective);
    }
  }
}

TEST(PointSmoothing, LiteralFormAtMuOneIsNotTheIdentity) {
  // As printed, eq. (3) at mu = 1 is stretch + shape: it still smooths. It
  // is the convex form at mu' = mu / (1 + mu) = 0.5 scaled by 2, so the two
  // give the same points.
  const SmoothingPoints p = NoisySubsection(20, 9);
  SmoothingOptions literal = WithMethod(SmoothingMethod::kExact, 1.0);
  literal.form = SmoothingForm::kLiteral;
  const SmoothingResult r = SmoothPoints(p, literal);
  EXPECT_GT(MaxDeviation(r.points, p), 0.01);  // mm; noise sigma is 0.05 mm
  const SmoothingResult half = SmoothPoints(p, WithMethod(SmoothingMethod::kExact, 0.5));
  EXPECT_LT(MaxDeviation(r.points, half.points), 1e-12 * RmsRadius(p) + 1e-12);
  literal.method = SmoothingMethod::kAugmentedLagrangian;
  EXPECT_LT(MaxDeviation(SmoothPoints(p, literal).points, half.points),
            kAgreementRelative * RmsRadius(p));
}

TEST(PointSmoothing, ReportsObjectiveIterationsAndTime) {
  const SmoothingPoints p = NoisySubsection(30, 4);
  for (SmoothingMethod m : kAllMethods) {
    const SmoothingOptions o = WithMethod(m);
    const SmoothingResult r = SmoothPoints(p, o);
    EXPECT_GE(r.report.iterations, 1) << SmoothingMethodName(m);
    EXPECT_GE(r.report.time_s, 0.0);
    EXPECT_DOUBLE_EQ(r.report.objective,
                     SmoothingObjective(r.points, p, o.StretchWeight(), o.ShapeWeight()));
    // Smoothing lowers the objective below the input's (which is feasible).
    EXPECT_LT(r.report.objective, SmoothingObjective(p, p, o.StretchWeight(), o.ShapeWeight()));
  }
}

TEST(PointSmoothing, TinySubsectionsAreReturnedUnchanged) {
  const SmoothingPoints two = {{0, 0, 0}, {1, 2, 3}};
  for (SmoothingMethod m : kAllMethods) {
    EXPECT_EQ(SmoothPoints(two, WithMethod(m)).points, two);
  }
  // Three points: one free point on the sphere, exact and AL agree.
  const SmoothingPoints three = {{0, 0, 0}, {1, 0.3, 0}, {2, 0, 0}};
  const SmoothingResult e = SmoothPoints(three, WithMethod(SmoothingMethod::kExact, 0.2));
  const SmoothingResult a =
      SmoothPoints(three, WithMethod(SmoothingMethod::kAugmentedLagrangian, 0.2));
  EXPECT_LT(MaxDeviation(e.points, a.points), 1e-7);
}

TEST(SmoothingOptions, ValidatesRangesAndParsesNames) {
  SmoothingOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.mu = 1.5;
  EXPECT_FALSE(o.IsValid(&why));
  SmoothingMethod m;
  EXPECT_TRUE(ParseSmoothingMethod("augmented_lagrangian", &m));
  EXPECT_EQ(m, SmoothingMethod::kAugmentedLagrangian);
  EXPECT_FALSE(ParseSmoothingMethod("sqp", &m));
  SmoothingForm f;
  EXPECT_TRUE(ParseSmoothingForm("literal", &f));
  EXPECT_EQ(f, SmoothingForm::kLiteral);
}

}  // namespace
}  // namespace tpfit
