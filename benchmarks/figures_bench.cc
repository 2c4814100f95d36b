// The figure-speed targets of issue 15, measured on the `tpfit` command as a
// user runs it (the --out artifacts and the figures are the command's job):
//   BM_FitOut/<file>:     `tpfit fit --out` against `tpfit fit` alone;
//                         counter out_over_fit, target <= 3.
//   BM_EvalFigures/<file>: `tpfit eval` with figures, every corpus file;
//                         target < 5 s.
// Each runs once per repetition (the machine is shared: read the median of
// --benchmark_repetitions). Wall times are the targets; the CPU counters
// (user + system of the command and its plot script) stay comparable when
// other jobs share the machine.

#include <benchmark/benchmark.h>
#include <glog/logging.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace tpfit {
namespace {

constexpr const char* kScratch = "/tmp/tpfit_bench_figures";

std::string DataFile(const std::string& name) { return std::string(TPFIT_DATA_DIR) + "/gcode/" + name; }

// CPU seconds (user + system) of every finished child process so far.
double ChildrenCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Run {
  double wall_s = 0.0;
  double cpu_s = 0.0;  // the command and its plot script: comparable on a busy machine
};

// Runs `tpfit ARGS` quietly. CHECK-fails on a non-zero exit.
Run RunTpfit(const std::string& args) {
  const std::string command = std::string(TPFIT_BINARY) + " " + args + " >/dev/null 2>&1";
  const double cpu0 = ChildrenCpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system(command.c_str());
  Run run;
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.cpu_s = ChildrenCpuSeconds() - cpu0;
  CHECK_EQ(rc, 0) << command;
  return run;
}

void BM_FitOut(benchmark::State& state, const std::string& file) {
  std::filesystem::create_directories(kScratch);
  const std::string fit = "fit " + DataFile(file) + " --tolerance 0.01 -o " + kScratch + "/fitted.nc";
  Run alone, with_out;
  for (auto _ : state) {
    alone = RunTpfit(fit);
    with_out = RunTpfit(fit + " --out " + kScratch + "/fit_out");
    state.SetIterationTime(with_out.wall_s);
  }
  state.counters["fit_alone_s"] = alone.wall_s;
  state.counters["fit_out_s"] = with_out.wall_s;
  state.counters["out_over_fit"] = with_out.wall_s / alone.wall_s;
  state.counters["cpu_out_over_fit"] = with_out.cpu_s / alone.cpu_s;
}

void BM_EvalFigures(benchmark::State& state, const std::string& file) {
  std::filesystem::create_directories(kScratch);
  Run run;
  for (auto _ : state) {
    run = RunTpfit("eval " + DataFile(file) + " --out " + kScratch + "/eval");
    state.SetIterationTime(run.wall_s);
  }
  state.counters["eval_s"] = run.wall_s;
  state.counters["eval_cpu_s"] = run.cpu_s;
}

void RegisterAll() {
  for (const char* file : {"linuxcnc_stellabee_raster_finish_inch.ngc", "gsender_mb31_relief_raster.nc"}) {
    benchmark::RegisterBenchmark(("BM_FitOut/" + std::string(file)).c_str(), BM_FitOut, std::string(file))
        ->Unit(benchmark::kSecond)
        ->UseManualTime()
        ->Iterations(1);
  }
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(TPFIT_DATA_DIR) + "/gcode")) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".nc" || ext == ".ngc" || ext == ".gcode") files.push_back(entry.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  for (const std::string& file : files) {
    benchmark::RegisterBenchmark(("BM_EvalFigures/" + file).c_str(), BM_EvalFigures, file)
        ->Unit(benchmark::kSecond)
        ->UseManualTime()
        ->Iterations(1);
  }
}

}  // namespace
}  // namespace tpfit

int main(int argc, char** argv) {
  google::InitGoogleLogging(argv[0]);
  tpfit::RegisterAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
