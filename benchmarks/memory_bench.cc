// Peak resident memory of one end-to-end run (read + fit + output +
// certificate + atomic write), one run per process so that ru_maxrss is
// that run's alone. Not a Google Benchmark loop: run-benchmarks.sh calls it
// once per configuration.
//   bench_memory (--file=NAME | --generate=MOVES) [--tolerance_mm=0.01]
//                [--window_points=0] [--threads=0]
// NAME is a file of data/gcode; MOVES generates a raster program in memory
// (benchmarks/raster_gcode.h). window_points 0 fits all runs at once (as
// `tpfit fit`); > 0 fits in windows (pipeline/streaming_fit.h). Prints one
// JSON object.

#include <glog/logging.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "benchmarks/end_to_end.h"
#include "benchmarks/raster_gcode.h"

namespace {

// The value of --key=value in argv, or `fallback`.
std::string Arg(int argc, char** argv, const std::string& key, const std::string& fallback) {
  const std::string prefix = "--" + key + "=";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind(prefix, 0) == 0) return a.substr(prefix.size());
  }
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  google::InitGoogleLogging(argv[0]);
  const std::string file = Arg(argc, argv, "file", "");
  const std::size_t generate = std::stoul(Arg(argc, argv, "generate", "0"));
  const double tolerance_mm = std::stod(Arg(argc, argv, "tolerance_mm", "0.01"));
  const std::size_t window_points = std::stoul(Arg(argc, argv, "window_points", "0"));
  const int threads = std::stoi(Arg(argc, argv, "threads", "0"));
  if (file.empty() == (generate == 0)) {
    std::fprintf(stderr, "usage: bench_memory (--file=NAME | --generate=MOVES) "
                         "[--tolerance_mm=MM] [--window_points=N] [--threads=N]\n");
    return 2;
  }
  const double wall0 = tpfit::bench::WallSeconds();
  tpfit::Program program;
  if (generate > 0) {
    tpfit::bench::RasterSpec spec;
    spec.moves = generate;
    std::string text = tpfit::bench::RasterGcode(spec);
    const tpfit::Status s = tpfit::ReadProgramText(text, "raster-sines", &program);
    CHECK(s.ok()) << s.message();
  } else {
    const tpfit::Status s = tpfit::ReadProgramFile(tpfit::bench::DataFile(file), &program);
    CHECK(s.ok()) << s.message();
  }
  const double read_rss_mb = tpfit::bench::PeakRssMb();
  const tpfit::bench::EndToEndStats stats = tpfit::bench::FitAndWrite(
      program, tolerance_mm, threads, window_points, "/tmp/tpfit_bench_memory.nc");
  std::printf(
      "{\"input\": \"%s\", \"tolerance_mm\": %g, \"window_points\": %zu, \"threads\": %d, "
      "\"g1_points\": %zu, \"windows\": %zu, \"violations\": %zu, \"max_deviation_mm\": %.6g, "
      "\"peak_rss_after_read_mb\": %.1f, \"peak_rss_mb\": %.1f, \"wall_s\": %.2f, "
      "\"cpu_s\": %.2f}\n",
      generate > 0 ? ("generated:" + std::to_string(generate)).c_str() : file.c_str(),
      tolerance_mm, window_points, threads, stats.g1_points, stats.windows, stats.violations,
      stats.max_deviation_mm, read_rss_mb, tpfit::bench::PeakRssMb(),
      tpfit::bench::WallSeconds() - wall0, tpfit::bench::ProcessCpuSeconds());
  return 0;
}
