// libFuzzer target: the whole `tpfit fit` job on small inputs: read, fit
// every run, build the output (the dialect chosen by the input's length)
// with its tolerance certificate. The
// certificate is recomputed here against the output geometry; a fitted run
// whose certificate disagrees, or whose geometry is not finite, aborts.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "evaluation/tolerance_check.h"
#include "io/dialects/spline_dialect.h"
#include "io/gcode_reader.h"
#include "pipeline/fit_output.h"
#include "pipeline/fit_toolpath.h"

namespace {
constexpr std::size_t kMaxInputBytes = 2048;  // keeps one execution short
constexpr double kToleranceMm = 0.01;
constexpr int kDecimals = 4;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxInputBytes) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  tpfit::Program program;
  if (!tpfit::ReadProgramText(text, "fuzz.nc", &program).ok()) return 0;

  tpfit::FitPipelineOptions options;
  options.tolerance_mm = kToleranceMm;
  options.threads = 1;
  // The input's length picks the dialect, so every dialect's printed
  // geometry (and its certificate) is exercised.
  constexpr tpfit::SplineDialect kDialects[] = {
      tpfit::SplineDialect::kG1, tpfit::SplineDialect::kLinuxCnc,
      tpfit::SplineDialect::kSinumerik, tpfit::SplineDialect::kSinumerikPoly,
      tpfit::SplineDialect::kFanuc};
  constexpr std::size_t kNumDialects = sizeof(kDialects) / sizeof(kDialects[0]);
  tpfit::SplineDialectOptions dialect;
  if (!tpfit::MakeDialectOptions(program, options, kDialects[size % kNumDialects], kDecimals,
                                 &dialect)
           .ok()) {
    return 0;
  }
  const tpfit::ToolPathFitResult fit = tpfit::FitToolPath(program.toolpath, options);
  if (fit.runs.size() != program.toolpath.runs.size()) std::abort();
  for (std::size_t r = 0; r < fit.runs.size(); ++r) {
    for (const tpfit::FittedPiece& piece : fit.runs[r].pieces) {
      for (const Eigen::Vector3d& p : piece.curve.control_points) {
        if (!p.allFinite()) std::abort();
      }
    }
    tpfit::RunOutput out;
    if (!tpfit::BuildRunOutput(program, r, fit.runs[r], options, dialect, &out).ok()) continue;
    const tpfit::ToleranceCheck again = tpfit::CheckTolerance(
        out.output_geometry, program.toolpath.runs[r].points_mm, kToleranceMm);
    if (again.violations != out.check.violations) std::abort();
    if (!std::isfinite(out.check.max_deviation_mm)) std::abort();
  }
  return 0;
}
