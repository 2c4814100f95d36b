// The tolerance band both ways on real and generated paths: (a) every input
// G1 point within the tolerance of the output, and (b) every point of the
// output within the tolerance of the input polyline. Direction (b) is
// re-measured here by dense sampling of the output geometry with an exact
// point-to-polyline distance, apart from the certificate's Bezier bound,
// which must never report less than what the samples see.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "geometry/curve_polyline_bound.h"
#include "io/dialects/spline_dialect.h"
#include "io/gcode_reader.h"
#include "pipeline/fit_output.h"
#include "pipeline/fit_toolpath.h"
#include "tests/apps/command_test_support.h"

namespace tpfit {
namespace {

namespace fs = std::filesystem;

constexpr int kSamplesPerSpan = 16;

struct SampledBand {
  double path_max_mm = 0.0;  // output samples to input polyline
  std::size_t samples = 0;
  std::size_t outside = 0;
};

// Dense samples of every output curve, each measured against the input
// polyline of its run.
void SampleOutput(const std::vector<BSplineCurve>& curves,
                  const std::vector<Eigen::Vector3d>& run_points, double tolerance_mm,
                  SampledBand* band) {
  const PolylineDistanceField field(run_points);
  for (const BSplineCurve& c : curves) {
    const std::vector<double> breaks = c.Breakpoints();
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
      for (int j = 0; j <= kSamplesPerSpan; ++j) {
        const double u = breaks[k] + (breaks[k + 1] - breaks[k]) * j / kSamplesPerSpan;
        const double d = field.Distance(c.Evaluate(u));
        band->path_max_mm = std::max(band->path_max_mm, d);
        ++band->samples;
        if (d > tolerance_mm) ++band->outside;
      }
    }
  }
}

struct BandOutcome {
  ToleranceCheck certificate;
  SampledBand sampled;
  std::size_t replaced_runs = 0;
};

FitPipelineOptions Options(double tolerance_mm) {
  FitPipelineOptions options;
  options.tolerance_mm = tolerance_mm;
  return options;
}

BandOutcome Measure(const Program& program, const ToolPathFitResult& fit, double tolerance_mm,
                    SplineDialect dialect) {
  const FitPipelineOptions options = Options(tolerance_mm);
  SplineDialectOptions dialect_options;
  const int decimals = program.units == LengthUnits::kInch ? 6 : 4;
  EXPECT_TRUE(MakeDialectOptions(program, options, dialect, decimals, &dialect_options).ok());
  BandOutcome out;
  out.certificate.tolerance_mm = tolerance_mm;
  for (std::size_t r = 0; r < program.toolpath.runs.size(); ++r) {
    if (!ShouldReplaceRun(fit.runs[r], program.toolpath.runs[r], 3)) continue;
    RunOutput run;
    EXPECT_TRUE(BuildRunOutput(program, r, fit.runs[r], options, dialect_options, &run).ok());
    MergeToleranceCheck(run.check, &out.certificate);
    SampleOutput(run.output_geometry, program.toolpath.runs[r].points_mm, tolerance_mm,
                 &out.sampled);
    ++out.replaced_runs;
  }
  return out;
}

BandOutcome FitAndMeasure(const Program& program, double tolerance_mm, SplineDialect dialect) {
  return Measure(program, FitToolPath(program.toolpath, Options(tolerance_mm)), tolerance_mm,
                 dialect);
}

Program Read(const fs::path& path) {
  Program program;
  const Status s = ReadProgramFile(path.string(), &program);
  EXPECT_TRUE(s.ok()) << s.message();
  return program;
}

void ExpectInsideBothWays(const BandOutcome& o, double tolerance_mm, const std::string& what) {
  EXPECT_EQ(o.certificate.violations, 0u) << what;
  EXPECT_LE(o.certificate.max_deviation_mm, tolerance_mm) << what;
  EXPECT_EQ(o.certificate.path_violations, 0u) << what;
  EXPECT_LE(o.certificate.path_max_deviation_mm, tolerance_mm) << what;
  EXPECT_EQ(o.sampled.outside, 0u) << what << ": " << o.sampled.outside << " of "
                                   << o.sampled.samples << " output samples outside";
  EXPECT_LE(o.sampled.path_max_mm, tolerance_mm) << what;
  // The certificate's bound is an upper bound of what sampling sees.
  EXPECT_GE(o.certificate.path_max_deviation_mm, o.sampled.path_max_mm - 1e-9) << what;
}

// The two places where the one-sided check passed a path that left the band
// by millimetres (slices of real CAM output, tests/data/band/).
TEST(TwoSidedBand, ReproductionSlicesStayInsideBothWays) {
  for (const char* name : {"cameo_long_move_slice.nc", "carbidecreate_vcarve_slice.nc"}) {
    const Program program = Read(fs::path(TPFIT_TEST_DATA_DIR) / "band" / name);
    for (const SplineDialect d :
         {SplineDialect::kG1, SplineDialect::kSinumerik, SplineDialect::kSinumerikPoly}) {
      // The default (span) method here, which may keep these V-carve and
      // relief moves as G1 at 0.01 mm (below the files' CAM tolerance); the
      // paper method below, which replaces them.
      const BandOutcome o = FitAndMeasure(program, 0.01, d);
      ExpectInsideBothWays(o, 0.01, std::string(name) + " " + SplineDialectName(d));
      FitPipelineOptions paper = Options(0.01);
      paper.method = FitMethod::kPaper;
      const BandOutcome p = Measure(program, FitToolPath(program.toolpath, paper), 0.01, d);
      EXPECT_GT(p.replaced_runs, 0u) << name;
      ExpectInsideBothWays(p, 0.01, std::string(name) + " paper " + SplineDialectName(d));
    }
  }
}

// A dense arc, one 5 mm straight move, a dense arc: the sparse middle is
// where a cubic through the points bulges.
Program LongSegmentProgram() {
  std::string text = "G21 G90 G17\nG0 X0 Y0 Z1\nG1 Z0 F1000\n";
  const auto add = [&text](double x, double y) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "X%.4f Y%.4f\n", x, y);
    text += buf;
  };
  const double r = 10.0;
  for (int i = 1; i <= 40; ++i) {  // quarter arc, 0.39 mm chords
    const double a = M_PI / 2 * i / 40.0;
    add(r * std::sin(a), r - r * std::cos(a));
  }
  const double x0 = r, y0 = r;
  add(x0, y0 + 5.0);  // the long move
  for (int i = 1; i <= 40; ++i) {
    const double a = M_PI / 2 * i / 40.0;
    add(x0 - r + r * std::cos(a), y0 + 5.0 + r * std::sin(a));
  }
  text += "G0 Z5\nM2\n";
  const fs::path path = fs::temp_directory_path() / "tpfit_long_segment_test.nc";
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  Program program = Read(path);
  fs::remove(path);
  return program;
}

TEST(TwoSidedBand, ALongMoveBetweenDenseArcsStaysInside) {
  const Program program = LongSegmentProgram();
  for (double tol : {0.01, 0.001}) {
    for (const SplineDialect d :
         {SplineDialect::kG1, SplineDialect::kSinumerik, SplineDialect::kSinumerikPoly}) {
      const BandOutcome o = FitAndMeasure(program, tol, d);
      // At 0.01 mm the arcs (0.0019 mm chord sagitta) have room to be
      // splines; at 0.001 mm a smooth curve cannot stay that close to the
      // chords, and the run may stay G1: the band must hold either way.
      if (tol == 0.01) {
        EXPECT_EQ(o.replaced_runs, 1u);
      }
      ExpectInsideBothWays(o, tol, "long segment at " + std::to_string(tol));
    }
  }
}

// At 0.001 mm a file over kLongFileLines lines is checked on its first
// kHeadLines lines: below these files' CAM tolerance most of a raster stays
// G1, and the rest repeats the head's strokes, while the whole of mb31 at
// 0.001 mm took half of CI's budget. At 0.01 mm every file is read whole.
constexpr std::size_t kLongFileLines = 100000;
constexpr std::size_t kHeadLines = 30000;

Program ReadForBand(const fs::path& path, double tolerance_mm) {
  std::string text = tpfit::test::ReadAll(path);
  EXPECT_FALSE(text.empty()) << path;
  const std::size_t lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  if (tolerance_mm < 0.01 && lines > kLongFileLines) {
    std::size_t end = 0;
    for (std::size_t k = 0; k < kHeadLines; ++k) end = text.find('\n', end) + 1;
    text.resize(end);
  }
  Program program;
  const Status s = ReadProgramText(text, path.string(), &program);
  EXPECT_TRUE(s.ok()) << s.message();
  return program;
}

// Every corpus file at 0.01 and 0.001 mm, g1 and both sinumerik dialects; one
// test per file and tolerance, so that the largest files' two halves run
// side by side.
class CorpusBand : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(CorpusBand, BothMaximaWithinTheTolerance) {
  const auto& [name, tol] = GetParam();
  const Program program = ReadForBand(fs::path(TPFIT_DATA_DIR) / "gcode" / name, tol);
  const ToolPathFitResult fit = FitToolPath(program.toolpath, Options(tol));
  for (const SplineDialect d :
       {SplineDialect::kG1, SplineDialect::kSinumerik, SplineDialect::kSinumerikPoly}) {
    const BandOutcome o = Measure(program, fit, tol, d);
    ExpectInsideBothWays(o, tol, name + " at " + std::to_string(tol) + " " + SplineDialectName(d));
  }
}

std::vector<std::string> CorpusFiles() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(TPFIT_DATA_DIR) / "gcode")) {
    const std::string ext = e.path().extension().string();
    if (ext == ".nc" || ext == ".ngc" || ext == ".gcode") names.push_back(e.path().filename());
  }
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, CorpusBand, ::testing::Combine(::testing::ValuesIn(CorpusFiles()),
                                           ::testing::Values(0.01, 0.001)),
    [](const ::testing::TestParamInfo<std::tuple<std::string, double>>& info) {
      std::string n = std::get<0>(info.param) +
                      (std::get<1>(info.param) == 0.01 ? "_at_0_01mm" : "_at_0_001mm");
      for (char& c : n) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return n;
    });

}  // namespace
}  // namespace tpfit
