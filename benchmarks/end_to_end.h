#pragma once
// The end-to-end job of `tpfit fit` without figures or evaluation, shared by
// the pipeline, scaling and memory benchmarks: read (file or text), fit every
// run, build the dialect lines and the tolerance certificate
// (pipeline/streaming_fit.h), write the program text atomically to a scratch
// file. Also the process CPU time and peak resident memory, so benchmarks
// can report CPU and wall time for multi-threaded work.

#include <glog/logging.h>
#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <string>
#include <string_view>

#include "base/atomic_file.h"
#include "io/gcode_reader.h"
#include "io/gcode_writer.h"
#include "pipeline/fit_output.h"
#include "pipeline/streaming_fit.h"

namespace tpfit::bench {

inline double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

inline double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Peak resident set of this process so far, MB (getrusage ru_maxrss).
inline double PeakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

inline std::string DataFile(const std::string& name) {
  return std::string(TPFIT_DATA_DIR) + "/gcode/" + name;
}

struct EndToEndStats {
  std::size_t g1_points = 0;  // run points (moves + 1 per run)
  std::size_t violations = 0;
  double max_deviation_mm = 0.0;
  std::size_t control_points = 0;
  std::size_t windows = 0;
  std::size_t output_bytes = 0;
};

// Fits an already read program and writes it to `output_path`.
inline EndToEndStats FitAndWrite(const Program& program, double tolerance_mm, int threads,
                                 std::size_t window_points, const std::string& output_path) {
  FitPipelineOptions options;
  options.tolerance_mm = tolerance_mm;
  options.threads = threads;
  SplineDialectOptions dialect;
  const int decimals = program.units == LengthUnits::kInch ? 6 : 4;
  Status s = MakeDialectOptions(program, options, SplineDialect::kG1, decimals, &dialect);
  CHECK(s.ok()) << s.message();
  WindowedFitOptions windowed;
  windowed.window_points = window_points;
  WindowedFitResult fit;
  s = FitProgramInWindows(program, options, dialect, windowed, &fit);
  CHECK(s.ok()) << s.message();
  std::string text;
  s = WriteProgramToString(program, fit.replacements, &text);
  CHECK(s.ok()) << s.message();
  s = WriteFileAtomically(output_path, text);
  CHECK(s.ok()) << s.message();
  EndToEndStats stats;
  for (const G1Run& run : program.toolpath.runs) stats.g1_points += run.points_mm.size();
  stats.violations = fit.total_check.violations;
  stats.max_deviation_mm = fit.total_check.max_deviation_mm;
  stats.control_points = fit.totals.control_points;
  stats.windows = fit.windows;
  stats.output_bytes = text.size();
  return stats;
}

inline EndToEndStats ReadFitAndWrite(const std::string& input_path, double tolerance_mm,
                                     int threads, std::size_t window_points,
                                     const std::string& output_path) {
  Program program;
  const Status s = ReadProgramFile(input_path, &program);
  CHECK(s.ok()) << s.message();
  return FitAndWrite(program, tolerance_mm, threads, window_points, output_path);
}

}  // namespace tpfit::bench
