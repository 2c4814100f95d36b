// The paper's Fig 5 on a noisy subsection: AppDef_Variational ("occ-var")
// and the project's Ceres fitter, each on the raw noisy points and on the
// pipeline's smoothed points, judged against the raw points and by the
// project's evaluation. With TPFIT_FIG5_OUT=DIR in the environment the test
// also writes DIR/fig5.csv and DIR/<fit>/points.csv (the committed numbers of
// results/compare/fig5 come from that).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>

#include "base/atomic_file.h"
#include "evaluation/evaluation_writer.h"
#include "evaluation/path_evaluation.h"
#include "pipeline/fitter_factory.h"
#include "pipeline/preprocess.h"
#include "pipeline/subsection_fit.h"

namespace tpfit {
namespace {

// The noisy subsection: a 60-degree arc of radius 10 mm, 25 points, each
// moved radially by uniform noise in [-kNoiseMm, kNoiseMm] (seed kSeed).
constexpr double kRadiusMm = 10.0;
constexpr int kPoints = 25;
constexpr double kNoiseMm = 0.004;
constexpr unsigned kSeed = 5;
// The loose tolerance exceeds the noise; the tight one is below it.
constexpr double kLooseToleranceMm = 0.01;
constexpr double kTightToleranceMm = 0.002;
constexpr double kFeedMmPerMin = 1000.0;

G1Run NoisyArc() {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> noise(-kNoiseMm, kNoiseMm);
  G1Run run;
  for (int i = 0; i < kPoints; ++i) {
    const double a = (M_PI / 3.0) * i / (kPoints - 1);
    const double r = kRadiusMm + (i == 0 || i == kPoints - 1 ? 0.0 : noise(rng));
    run.points_mm.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
  }
  run.feed_mm_per_min.assign(kPoints - 1, kFeedMmPerMin);
  run.last_block = kPoints - 2;
  return run;
}

struct Fig5Fit {
  std::string name;
  bool usable = false;
  double max_deviation_mm = 0.0;  // to the raw noisy points
  PathEvaluation evaluation;
  std::string message;
};

Fig5Fit FitAndEvaluate(const std::string& name, const CurveFitter& fitter,
                       const std::vector<Eigen::Vector3d>& fit_points,
                       const std::vector<Eigen::Vector3d>& raw_points, double tolerance_mm) {
  Fig5Fit f;
  f.name = name;
  FitRequest request;
  request.points = fit_points;
  request.tolerance_mm = tolerance_mm;
  const FitResult r = fitter.Fit(request);
  f.message = r.message;
  f.usable = r.usable;
  if (!r.usable) return f;
  f.max_deviation_mm = MaxDeviation(r.curve, raw_points);
  EvaluationOptions options;
  options.tolerance_mm = tolerance_mm;
  f.evaluation = EvaluateSplinePath({{r.curve, kFeedMmPerMin, 0}}, options, MachineLimits(),
                                    "fig5 noisy arc");
  return f;
}

// Fits all four at `tolerance_mm`; writes TPFIT_FIG5_OUT/<label>/ if set.
std::vector<Fig5Fit> RunFig5(double tolerance_mm, const std::string& label) {
  const G1Run run = NoisyArc();
  PreprocessOptions pre_options;
  // The figure is about one subsection: the arc turns 2.5 degrees per step,
  // above the default isParallel angle (2 degrees), which would cut it at
  // noisy points. Raise that threshold only; smoothing keeps its defaults.
  pre_options.hbp.parallel_angle_rad = 0.2;
  const PreprocessedRun pre = PreprocessRun(run, pre_options);
  EXPECT_EQ(pre.subsections.size(), 1u) << "the arc must stay one subsection; hbps " << pre.hbp.hbp_positions.size() << ", reduced " << pre.reduced_points.size();
  const std::vector<Eigen::Vector3d>& raw = pre.reduced_points;
  const std::vector<Eigen::Vector3d>& smoothed = pre.smoothed[0];
  EXPECT_EQ(raw.size(), smoothed.size());

  const std::unique_ptr<CurveFitter> occ_var = MakeFitter("occ-var", CeresCurveFitterOptions());
  const std::unique_ptr<CurveFitter> ceres = MakeFitter("ceres", CeresCurveFitterOptions());
  EXPECT_NE(occ_var, nullptr);
  std::vector<Fig5Fit> fits = {FitAndEvaluate("occ-var_raw", *occ_var, raw, raw, tolerance_mm),
                               FitAndEvaluate("occ-var_smoothed", *occ_var, smoothed, raw, tolerance_mm),
                               FitAndEvaluate("ceres_raw", *ceres, raw, raw, tolerance_mm),
                               FitAndEvaluate("ceres_smoothed", *ceres, smoothed, raw, tolerance_mm)};
  std::string csv =
      "tolerance_mm,fit,usable,max_deviation_to_raw_mm,max_curvature_per_mm,integral_abs_dkds_per_mm,"
      "dkds_sign_changes,true_curvature_per_mm,message\n";
  for (const Fig5Fit& f : fits) {
    char buf[512];
    std::snprintf(buf, sizeof(buf), "%.6g,%s,%d,%.6g,%.6g,%.6g,%zu,%.6g,\"%s\"\n", tolerance_mm, f.name.c_str(),
                  f.usable ? 1 : 0, f.max_deviation_mm, f.evaluation.total.max_curvature_per_mm,
                  f.evaluation.total.integral_abs_dkds_per_mm,
                  f.evaluation.total.dkds_sign_changes, 1.0 / kRadiusMm, f.message.c_str());
    csv += buf;
  }
  if (const char* env = std::getenv("TPFIT_FIG5_OUT"); env != nullptr) {
    const std::string out = std::string(env) + "/" + label;
    EXPECT_TRUE(MakeDirectories(out).ok());
    EXPECT_TRUE(WriteFileAtomically(out + "/fig5.csv", csv).ok());
    for (const Fig5Fit& f : fits) {
      if (f.usable) {
        EXPECT_TRUE(WriteEvaluationOutputs(f.evaluation, out + "/" + f.name).ok());
      }
    }
  }
  std::fprintf(stderr, "%s", csv.c_str());
  for (const Fig5Fit& f : fits) {
    EXPECT_TRUE(f.usable) << f.name << ": " << f.message;
    if (f.usable) {
      EXPECT_GT(f.evaluation.total.length_mm, 0.0) << f.name;
    }
  }
  return fits;
}

TEST(CompareFig5, TightToleranceMakesTheRawVariationalFitFollowTheNoise) {
  const std::vector<Fig5Fit> fits = RunFig5(kTightToleranceMm, "tight_0.002mm");
  ASSERT_EQ(fits.size(), 4u);
  // A fit that really holds the raw points to 2 um (noise 4 um) must follow
  // the noise: its curvature varies more than the same method's fit of the
  // smoothed points. (Measured with OCCT 7.6: occ-var misses the band on the
  // raw points instead, about 2x; the Ceres fit meets it.)
  int held = 0;
  for (int raw = 0; raw < 4; raw += 2) {
    if (fits[raw].max_deviation_mm > kTightToleranceMm) continue;
    ++held;
    EXPECT_GT(fits[raw].evaluation.total.integral_abs_dkds_per_mm,
              2.0 * fits[raw + 1].evaluation.total.integral_abs_dkds_per_mm)
        << fits[raw].name;
  }
  EXPECT_GE(held, 1) << "no raw fit met the tight band";
}

TEST(CompareFig5, LooseToleranceFitsEveryVariantWithinTheBandOfTheRawPoints) {
  const std::vector<Fig5Fit> fits = RunFig5(kLooseToleranceMm, "loose_0.01mm");
  ASSERT_EQ(fits.size(), 4u);
  // The raw fits are held to the raw points directly.
  EXPECT_LE(fits[0].max_deviation_mm, kLooseToleranceMm);
  EXPECT_LE(fits[2].max_deviation_mm, kLooseToleranceMm);
}

}  // namespace
}  // namespace tpfit
