// "Nothing lost" over every corpus file in data/gcode/: the non-G1 blocks
// of input and output are identical in order and text, the start and end of
// every G1 run and every hard break point are reproduced to the printed
// precision, and each fitted run's length stays within tolerance-derived
// bounds of the input's.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "io/gcode_reader.h"
#include "pipeline/fit_pipeline_options.h"
#include "pipeline/hbp_identification.h"
#include "pipeline/run_fit.h"
#include "tests/reliability/fit_output_support.h"

namespace tpfit {
namespace {

namespace fs = std::filesystem;

constexpr double kToleranceMm = 0.01;
constexpr double kCoincidentMm = 1e-9;  // slack for float noise on top of round-off

std::vector<std::string> CorpusFiles() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(fs::path(TPFIT_DATA_DIR) / "gcode")) {
    const std::string ext = e.path().extension().string();
    if (ext == ".nc" || ext == ".ngc" || ext == ".gcode") files.push_back(e.path().filename());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class NothingLost : public ::testing::TestWithParam<std::string> {};

// Index of the first vertex at or after `from` within `eps` of `p`, or
// vertices.size().
std::size_t FindVertex(const std::vector<Eigen::Vector3d>& vertices, std::size_t from,
                       const Eigen::Vector3d& p, double eps) {
  for (std::size_t i = from; i < vertices.size(); ++i) {
    if ((vertices[i] - p).norm() <= eps) return i;
  }
  return vertices.size();
}

TEST_P(NothingLost, BlocksRunEndsHardBreaksAndLengthsSurviveTheFit) {
  const fs::path input = fs::path(TPFIT_DATA_DIR) / "gcode" / GetParam();
  const fs::path dir = testing::FreshTempDir("nothing_lost_" + fs::path(GetParam()).stem().string());
  const fs::path output = dir / "out.nc";
  const testing::ChildResult r = testing::FitWithBinary(input, kToleranceMm, output);
  ASSERT_FALSE(r.timed_out || r.signalled) << r.output;
  ASSERT_EQ(r.exit_code, 0) << r.output;

  Program in, out;
  ASSERT_TRUE(ReadProgramFile(input.string(), &in).ok());
  const Status read_out = ReadProgramFile(output.string(), &out);
  ASSERT_TRUE(read_out.ok()) << read_out.message();

  // Every non-G1 block, verbatim and in order.
  const std::vector<std::string> in_other = testing::NonG1BlockTexts(in);
  const std::vector<std::string> out_other = testing::NonG1BlockTexts(out);
  ASSERT_EQ(in_other.size(), out_other.size());
  for (std::size_t i = 0; i < in_other.size(); ++i) {
    ASSERT_EQ(in_other[i], out_other[i]) << "non-G1 block " << i;
  }

  // Run by run: ends, hard breaks, length.
  ASSERT_EQ(in.toolpath.runs.size(), out.toolpath.runs.size());
  const int decimals = in.units == LengthUnits::kInch ? 6 : 4;
  FitPipelineOptions fit_options;
  fit_options.tolerance_mm = kToleranceMm;
  std::size_t hbps_checked = 0;
  double worst_excess_mm = -1e300;
  for (std::size_t k = 0; k < in.toolpath.runs.size(); ++k) {
    SCOPED_TRACE("run " + std::to_string(k));
    const G1Run& a = in.toolpath.runs[k];
    const G1Run& b = out.toolpath.runs[k];
    ASSERT_FALSE(b.points_mm.empty());
    // The input may carry more decimals than are printed: allow one
    // round-off in the run's units.
    const double eps = testing::PrintedRoundOffMm(decimals, a.units) + kCoincidentMm;
    EXPECT_LE((a.points_mm.front() - b.points_mm.front()).norm(), eps);
    EXPECT_LE((a.points_mm.back() - b.points_mm.back()).norm(), eps);
    if (a.points_mm.size() >= 3) {
      // The breaks the default method keeps exactly: the paper's HBPs, or
      // the span method's corners, feed changes and run ends.
      const RunPlan plan = PlanRun(a, fit_options);
      std::vector<std::size_t> breaks = plan.pre.hbp.hbp_indices;
      if (plan.method == FitMethod::kSpan) {
        breaks.clear();
        for (const RunPlan::Span& span : plan.spans) {
          breaks.push_back(plan.pre.hbp.reduced_indices[span.first_point]);
        }
        if (!plan.spans.empty()) {
          breaks.push_back(plan.pre.hbp.reduced_indices[plan.spans.back().last_point]);
        }
      }
      std::size_t at = 0;
      for (std::size_t index : breaks) {
        const std::size_t found = FindVertex(b.points_mm, at, a.points_mm[index], eps);
        ASSERT_LT(found, b.points_mm.size())
            << "hard break " << index << " at (" << a.points_mm[index].transpose()
            << ") is not an output vertex";
        at = found;
        ++hbps_checked;
      }
    }
    // Each input point p_i lies within the tolerance of the output and the
    // output passes them in order, so it is at least as long as the input's
    // polyline shortened by 2 tol per move. (No upper bound is asserted:
    // a curve may wander inside the band between input points; the largest
    // excess is reported as a test property.)
    const double in_length = testing::PolylineLength(a.points_mm);
    const double out_length = testing::PolylineLength(b.points_mm);
    const double margin = 2.0 * (kToleranceMm + eps) * static_cast<double>(a.num_moves());
    EXPECT_GE(out_length, in_length - margin);
    worst_excess_mm = std::max(worst_excess_mm, out_length - in_length - margin);
  }
  RecordProperty("worst_length_excess_over_bound_mm", std::to_string(worst_excess_mm));
  EXPECT_EQ(hbps_checked > 0, in.toolpath.TotalG1Moves() >= 2);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Corpus, NothingLost, ::testing::ValuesIn(CorpusFiles()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = fs::path(info.param).stem().string();
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace tpfit
