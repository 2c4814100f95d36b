// End-to-end properties of the fitting pipeline (paper section 3) on
// synthetic runs, each checked by measurements independent of the stage
// that produced the result.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "evaluation/tolerance_check.h"
#include "geometry/curve_operations.h"
#include "geometry/point_curve_distance.h"
#include "geometry/test_bspline_curves.h"
#include "geometry/test_curves.h"
#include "pipeline/fit_pipeline_options.h"
#include "pipeline/fit_toolpath.h"
#include "pipeline/fitter_factory.h"
#include "pipeline/run_fit.h"

namespace tpfit {
namespace {

constexpr double kTolerance = 0.01;           // mm
constexpr double kG2PositionMm = 1e-9;        // issue: position < 1e-9 mm
constexpr double kG2TangentRad = 1e-6;        // tangent angle < 1e-6 rad
constexpr double kG2CurvatureRelative = 1e-4; // curvature-vector difference, relative

G1Run RunOf(const std::vector<Eigen::Vector3d>& points, double feed = 1000.0) {
  G1Run run;
  run.points_mm = points;
  run.feed_mm_per_min.assign(points.size() - 1, feed);
  return run;
}

RunFitResult Fit(const G1Run& run, const FitPipelineOptions& options) {
  const auto fitter = MakeFitter(options.fitter, options.C2FitOptions());
  return FitRun(run, options, *fitter);
}

// Position, unit tangent and curvature vector k N from the curve's own
// derivatives (formulas written out here, not taken from the blend code).
struct EndState {
  Eigen::Vector3d p, t, kn;
};
EndState StateAt(const BSplineCurve& c, double u) {
  Eigen::Vector3d d[3];
  c.EvaluateDerivatives(u, 2, d);
  const double speed2 = d[1].squaredNorm();
  return {d[0], d[1].normalized(), (d[2] - d[1] * (d[1].dot(d[2]) / speed2)) / speed2};
}

std::vector<BSplineCurve> Curves(const RunFitResult& fit) {
  std::vector<BSplineCurve> out;
  for (const FittedPiece& p : fit.pieces) out.push_back(p.curve);
  return out;
}

// A smooth 3-D path long enough for several subsections and soft breaks.
std::vector<Eigen::Vector3d> NoisyHelix(std::uint64_t seed) {
  const AnalyticSamples h = Helix(20.0, 1.5, 2.5 * M_PI, 240);
  return AddGaussianNoise(h.points, 0.002, seed);
}

// The paper method's subsections and blends (pipeline.method = paper).
TEST(FitPipeline, EveryPointOfANoisyHelixIsInsideTheToleranceBand) {
  FitPipelineOptions options;
  options.method = FitMethod::kPaper;
  options.tolerance_mm = kTolerance;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const G1Run run = RunOf(NoisyHelix(seed));
    const RunFitResult fit = Fit(run, options);
    const ToleranceCheck check = CheckTolerance(Curves(fit), run.points_mm, kTolerance);
    EXPECT_EQ(check.violations, 0u) << "seed " << seed << " max " << check.max_deviation_mm;
    EXPECT_LE(check.max_deviation_mm, options.FitToleranceMm() + 1e-12);
    EXPECT_GT(fit.stats.cubic_subsections, 3u);
    // Fewer control points than data points on a smooth path, blends (7
    // control points each) included.
    EXPECT_LT(fit.stats.control_points, run.points_mm.size() * 3 / 4);
  }
}

TEST(FitPipeline, BlendedSoftBreaksAreG2MeasuredNumerically) {
  FitPipelineOptions options;
  options.method = FitMethod::kPaper;
  options.tolerance_mm = kTolerance;
  const G1Run run = RunOf(NoisyHelix(7));
  const RunFitResult fit = Fit(run, options);
  ASSERT_GT(fit.stats.blends, 2u);
  int joints = 0;
  for (std::size_t i = 0; i < fit.pieces.size(); ++i) {
    if (fit.pieces[i].kind != FittedPiece::Kind::kBlend) continue;
    ASSERT_GT(i, 0u);
    ASSERT_LT(i + 1, fit.pieces.size());
    const BSplineCurve& left = fit.pieces[i - 1].curve;
    const BSplineCurve& blend = fit.pieces[i].curve;
    const BSplineCurve& right = fit.pieces[i + 1].curve;
    for (const auto& [a, b] : {std::make_pair(StateAt(left, left.EndParameter()),
                                              StateAt(blend, blend.StartParameter())),
                               std::make_pair(StateAt(blend, blend.EndParameter()),
                                              StateAt(right, right.StartParameter()))}) {
      EXPECT_LT((a.p - b.p).norm(), kG2PositionMm);
      EXPECT_LT(std::atan2(a.t.cross(b.t).norm(), a.t.dot(b.t)), kG2TangentRad);
      const double scale = std::max({a.kn.norm(), b.kn.norm(), 1e-3});
      EXPECT_LT((a.kn - b.kn).norm() / scale, kG2CurvatureRelative);
      ++joints;
    }
  }
  EXPECT_EQ(joints, 2 * static_cast<int>(fit.stats.blends));
}

TEST(FitPipeline, CubicSubsectionPiecesAreC2Inside) {
  FitPipelineOptions options;
  const RunFitResult fit = Fit(RunOf(NoisyHelix(11)), options);
  for (const FittedPiece& p : fit.pieces) {
    if (p.curve.degree != 3) continue;
    // Simple interior knots: a cubic is C2 across each of them.
    const std::vector<double>& k = p.curve.knots;
    for (std::size_t i = 4; i + 4 < k.size(); ++i) EXPECT_LT(k[i], k[i + 1]) << "knot " << i;
    // And numerically: the second derivative agrees from both sides.
    for (double u : p.curve.Breakpoints()) {
      if (u <= p.curve.StartParameter() || u >= p.curve.EndParameter()) continue;
      Eigen::Vector3d lo[3], hi[3];
      p.curve.EvaluateDerivatives(u - 1e-9, 2, lo);
      p.curve.EvaluateDerivatives(u + 1e-9, 2, hi);
      EXPECT_LT((lo[2] - hi[2]).norm(), 1e-4 * (1.0 + lo[2].norm()));
    }
  }
}

TEST(FitPipeline, RecoversACubicBSplineSampledDensely) {
  const BSplineCurve truth = WavyTestCurve();
  std::vector<Eigen::Vector3d> samples;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const double u = truth.StartParameter() +
                     (truth.EndParameter() - truth.StartParameter()) * i / (n - 1);
    samples.push_back(truth.Evaluate(u));
  }
  FitPipelineOptions options;
  options.tolerance_mm = 0.001;
  const RunFitResult fit = Fit(RunOf(samples), options);
  // Both ways: the fit is close to the true curve, the true curve to the fit.
  std::vector<Eigen::Vector3d> fitted_points;
  for (const FittedPiece& p : fit.pieces) {
    for (int i = 0; i <= 50; ++i) {
      fitted_points.push_back(p.curve.Evaluate(
          p.curve.StartParameter() + (p.curve.EndParameter() - p.curve.StartParameter()) * i / 50));
    }
  }
  double worst = 0.0;
  for (double d : DistancesToCurve(truth, fitted_points)) worst = std::max(worst, d);
  EXPECT_LT(worst, options.tolerance_mm);
  const ToleranceCheck back = CheckTolerance(Curves(fit), samples, options.tolerance_mm);
  EXPECT_EQ(back.violations, 0u);
  EXPECT_EQ(fit.stats.polyline_subsections, 0u);
}

TEST(FitPipeline, CornersStaySharpAndAreReproducedExactly) {
  // A square: its corners are hard breaks, kept exactly.
  const AnalyticSamples sq =
      Polygon({{0, 0, 0}, {20, 0, 0}, {20, 20, 0}, {0, 20, 0}, {0, 0, 0}}, 0.5);
  const G1Run run = RunOf(sq.points);
  const RunFitResult fit = Fit(run, FitPipelineOptions());
  for (const Eigen::Vector3d& corner :
       {Eigen::Vector3d(20, 0, 0), Eigen::Vector3d(20, 20, 0), Eigen::Vector3d(0, 20, 0)}) {
    bool found = false;
    for (const FittedPiece& p : fit.pieces) {
      found |= (p.curve.control_points.back() - corner).norm() == 0.0;
    }
    EXPECT_TRUE(found) << corner.transpose();
  }
  EXPECT_EQ(CheckTolerance(Curves(fit), run.points_mm, 0.01).violations, 0u);
}

TEST(FitPipeline, OutputDoesNotDependOnTheThreadCount) {
  ToolPath path;
  for (std::uint64_t seed : {21u, 22u, 23u}) path.runs.push_back(RunOf(NoisyHelix(seed)));
  FitPipelineOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const ToolPathFitResult a = FitToolPath(path, one);
  const ToolPathFitResult b = FitToolPath(path, two);
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t r = 0; r < a.runs.size(); ++r) {
    ASSERT_EQ(a.runs[r].pieces.size(), b.runs[r].pieces.size());
    for (std::size_t i = 0; i < a.runs[r].pieces.size(); ++i) {
      EXPECT_EQ(a.runs[r].pieces[i].curve.knots, b.runs[r].pieces[i].curve.knots);
      EXPECT_EQ(a.runs[r].pieces[i].curve.control_points, b.runs[r].pieces[i].curve.control_points);
    }
  }
}

}  // namespace
}  // namespace tpfit
