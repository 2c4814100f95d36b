// Per-stage and end-to-end throughput of the fitting pipeline on the largest
// corpus file (data/gcode/gsender_mb31_relief_raster.nc) unless named
// otherwise. Every benchmark reports "us/pt" (time per input G1 point) and
// "pts/s"; multi-threaded ones also report process CPU time ("cpu_s") next
// to the wall time, since Google Benchmark's own CPU time is the main
// thread's only.
//   stages:   Parse, HardBreaks, Smoothing/<method>, Fitter/<name> (the same
//             subsections for every fitter), Blend, ToleranceCheck,
//             RunOutput (dialect lines + certificate), WriteProgram
//   end to end: EndToEnd/<file>/<tolerance> (read + fit + output +
//             certificate + atomic write, as `tpfit fit` without --out),
//             Threads/<n> (mb31 at 0.01 mm)

#include <benchmark/benchmark.h>

#include <ctime>
#include <glog/logging.h>

#include <algorithm>
#include <memory>

#include "benchmarks/end_to_end.h"
#include "pipeline/blend_stage.h"
#include "pipeline/fit_toolpath.h"
#include "pipeline/fitter_factory.h"
#include "pipeline/preprocess.h"
#include "solvers/smoothing_problem.h"

namespace tpfit {
namespace {

constexpr double kToleranceMm = 0.01;
constexpr std::size_t kFitterSubsections = 300;    // subsections every fitter fits
constexpr std::size_t kCeresSmoothingSubsections = 200;
constexpr std::size_t kPreparedRuns = 4;           // runs fitted for the later stages
const char* const kLargest = "gsender_mb31_relief_raster.nc";

const Program& Corpus() {
  static const Program program = [] {
    Program p;
    const Status s = ReadProgramFile(bench::DataFile(kLargest), &p);
    CHECK(s.ok()) << s.message();
    return p;
  }();
  return program;
}

std::size_t RunPoints(const ToolPath& path) {
  std::size_t n = 0;
  for (const G1Run& run : path.runs) n += run.points_mm.size();
  return n;
}

void PerPoint(benchmark::State& state, std::size_t points_per_iteration) {
  const double total = static_cast<double>(points_per_iteration) * state.iterations();
  state.counters["pts/s"] = benchmark::Counter(total, benchmark::Counter::kIsRate);
  state.counters["us/pt"] = benchmark::Counter(
      total * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["points"] = static_cast<double>(points_per_iteration);
}

FitPipelineOptions Options(double tolerance_mm = kToleranceMm) {
  FitPipelineOptions o;
  o.tolerance_mm = tolerance_mm;
  return o;
}

void BM_Parse(benchmark::State& state) {
  const std::string path = bench::DataFile(kLargest);
  std::size_t points = 0;
  for (auto _ : state) {
    Program p;
    const Status s = ReadProgramFile(path, &p);
    CHECK(s.ok()) << s.message();
    points = RunPoints(p.toolpath);
    benchmark::DoNotOptimize(p.blocks.data());
  }
  PerPoint(state, points);
}
BENCHMARK(BM_Parse)->Unit(benchmark::kMillisecond);

void BM_HardBreaks(benchmark::State& state) {
  const ToolPath& path = Corpus().toolpath;
  const HbpOptions o;
  for (auto _ : state) {
    for (const G1Run& run : path.runs) {
      benchmark::DoNotOptimize(IdentifyHardBreaks(run.points_mm, run.feed_mm_per_min, o));
    }
  }
  PerPoint(state, RunPoints(path));
}
BENCHMARK(BM_HardBreaks)->Unit(benchmark::kMillisecond);

// The file's subsections (reduced points, unsmoothed) and the fitted first runs.
struct Prepared {
  std::vector<std::vector<Eigen::Vector3d>> subsections;
  std::vector<RunPlan> plans;                 // first kPreparedRuns runs
  std::vector<std::vector<SpanFitResult>> unblended;  // their spans, blending off
  ToolPath fitted_path;                       // those runs
};

const Prepared& Prepare() {
  static const Prepared p = [] {
    Prepared out;
    FitPipelineOptions o = Options();
    PreprocessOptions raw = o.preprocess;
    raw.smoothing.enabled = false;
    for (const G1Run& run : Corpus().toolpath.runs) {
      const PreprocessedRun pre = PreprocessRun(run, raw);
      for (const Subsection& s : pre.subsections) {
        out.subsections.emplace_back(pre.reduced_points.begin() + s.first,
                                     pre.reduced_points.begin() + s.last + 1);
      }
    }
    const std::unique_ptr<CurveFitter> fitter = MakeFitter(o.fitter, o.c2_fit);
    FitPipelineOptions no_blend = o;
    no_blend.blend_enabled = false;
    for (std::size_t r = 0; r < kPreparedRuns; ++r) {
      const G1Run& run = Corpus().toolpath.runs[r];
      out.fitted_path.runs.push_back(run);
      out.plans.push_back(PlanRun(run, o));
      std::vector<SpanFitResult> spans;
      for (std::size_t s = 0; s < out.plans.back().spans.size(); ++s) {
        spans.push_back(FitSpan(run, out.plans.back(), s, no_blend, *fitter));
      }
      out.unblended.push_back(std::move(spans));
    }
    return out;
  }();
  return p;
}

void BM_Smoothing(benchmark::State& state) {
  const Prepared& p = Prepare();
  SmoothingOptions o;
  o.method = static_cast<SmoothingMethod>(state.range(0));
  const std::size_t count = o.method == SmoothingMethod::kExact
                                ? p.subsections.size()
                                : std::min(kCeresSmoothingSubsections, p.subsections.size());
  std::size_t points = 0;
  for (std::size_t s = 0; s < count; ++s) points += p.subsections[s].size();
  for (auto _ : state) {
    for (std::size_t s = 0; s < count; ++s) {
      benchmark::DoNotOptimize(SmoothPoints(p.subsections[s], o));
    }
  }
  PerPoint(state, points);
  state.SetLabel(std::string(SmoothingMethodName(o.method)) + ", " + std::to_string(count) +
                 " subsections");
}
BENCHMARK(BM_Smoothing)
    ->Arg(static_cast<int>(SmoothingMethod::kExact))
    ->Arg(static_cast<int>(SmoothingMethod::kAugmentedLagrangian))
    ->Arg(static_cast<int>(SmoothingMethod::kPenalty))
    ->Unit(benchmark::kMillisecond);

// One C2 fitter on the first kFitterSubsections subsections (their reduced
// points, ends fixed, at the pipeline's fit tolerance): the same requests for
// every fitter, so the us/pt of "ceres" and "occ-p2b" are comparable.
std::vector<FitRequest> FitterRequests(std::size_t* points) {
  const Prepared& p = Prepare();
  const FitPipelineOptions o = Options();
  std::vector<FitRequest> requests;
  *points = 0;
  for (std::size_t s = 0; s < p.subsections.size() && requests.size() < kFitterSubsections; ++s) {
    if (p.subsections[s].size() < 4) continue;
    FitRequest r;
    r.points = p.subsections[s];
    r.tolerance_mm = o.FitToleranceMm();
    *points += r.points.size();
    requests.push_back(std::move(r));
  }
  return requests;
}

void BM_Fitter(benchmark::State& state, const std::string& name) {
  const std::unique_ptr<CurveFitter> fitter = MakeFitter(name, Options().c2_fit);
  CHECK(fitter != nullptr);
  std::size_t points = 0;
  const std::vector<FitRequest> requests = FitterRequests(&points);
  std::size_t usable = 0;
  for (auto _ : state) {
    usable = 0;
    for (const FitRequest& r : requests) usable += fitter->Fit(r).usable ? 1 : 0;
  }
  PerPoint(state, points);
  state.SetLabel(name + ", " + std::to_string(requests.size()) + " subsections, " +
                 std::to_string(usable) + " usable");
}

// The ratio in one loop: "ceres" and "occ-p2b" take turns on the
// same requests every iteration, so load changes on a shared machine hit
// both alike. Counters: thread CPU us per point of each and their ratio.
void BM_FitterRatio(benchmark::State& state) {
  const FitPipelineOptions o = Options();
  const std::unique_ptr<CurveFitter> ceres = MakeFitter("ceres", o.c2_fit);
  const std::unique_ptr<CurveFitter> p2b = MakeFitter("occ-p2b", o.c2_fit);
  if (p2b == nullptr) {
    state.SkipWithError("built without OpenCASCADE");
    return;
  }
  std::size_t points = 0;
  const std::vector<FitRequest> requests = FitterRequests(&points);
  const auto thread_cpu = [] {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
  };
  double ceres_s = 0.0;
  double p2b_s = 0.0;
  for (auto _ : state) {
    const double t0 = thread_cpu();
    for (const FitRequest& r : requests) benchmark::DoNotOptimize(ceres->Fit(r).usable);
    const double t1 = thread_cpu();
    for (const FitRequest& r : requests) benchmark::DoNotOptimize(p2b->Fit(r).usable);
    ceres_s += t1 - t0;
    p2b_s += thread_cpu() - t1;
  }
  const double total = static_cast<double>(points) * state.iterations();
  state.counters["ceres_us/pt"] = 1e6 * ceres_s / total;
  state.counters["p2b_us/pt"] = 1e6 * p2b_s / total;
  state.counters["ceres/p2b"] = ceres_s / p2b_s;
  state.SetLabel(std::to_string(requests.size()) + " subsections, " + std::to_string(points) +
                 " points");
}
BENCHMARK(BM_FitterRatio)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_Blend(benchmark::State& state) {
  const Prepared& p = Prepare();
  const FitPipelineOptions o = Options();
  std::size_t joints = 0;
  for (auto _ : state) {
    joints = 0;
    for (std::size_t r = 0; r < p.plans.size(); ++r) {
      for (const SpanFitResult& span : p.unblended[r]) {
        std::vector<FittedPiece> pieces = span.pieces;
        RunFitStats stats;
        std::vector<std::string> notes;
        BlendSoftBreaks(o, p.plans[r].pre.reduced_points, p.plans[r].pre.hbp.reduced_indices,
                        &pieces, &stats, &notes);
        joints += stats.soft_breaks;
      }
    }
  }
  PerPoint(state, RunPoints(p.fitted_path));
  state.SetLabel(std::to_string(kPreparedRuns) + " runs");
}
BENCHMARK(BM_Blend)->Unit(benchmark::kMillisecond);

// Output lines and printed geometry of the fitted first runs.
struct Outputs {
  Program program;  // the first runs only
  std::vector<RunOutput> runs;
};

const Outputs& PrepareOutputs() {
  static const Outputs out = [] {
    Outputs o;
    o.program = Corpus();
    o.program.toolpath.runs.resize(kPreparedRuns);
    const FitPipelineOptions options = Options();
    const ToolPathFitResult fit = FitToolPath(o.program.toolpath, options);
    SplineDialectOptions dialect;
    CHECK(MakeDialectOptions(o.program, options, SplineDialect::kG1, 4, &dialect).ok());
    for (std::size_t r = 0; r < fit.runs.size(); ++r) {
      RunOutput run;
      CHECK(BuildRunOutput(o.program, r, fit.runs[r], options, dialect, &run).ok());
      o.runs.push_back(std::move(run));
    }
    return o;
  }();
  return out;
}

void BM_ToleranceCheck(benchmark::State& state) {
  const Outputs& o = PrepareOutputs();
  for (auto _ : state) {
    for (std::size_t r = 0; r < o.runs.size(); ++r) {
      benchmark::DoNotOptimize(CheckTolerance(o.runs[r].output_geometry,
                                              o.program.toolpath.runs[r].points_mm, kToleranceMm));
    }
  }
  PerPoint(state, RunPoints(o.program.toolpath));
}
BENCHMARK(BM_ToleranceCheck)->Unit(benchmark::kMillisecond);

void BM_RunOutput(benchmark::State& state) {
  const Prepared& p = Prepare();
  const Outputs& o = PrepareOutputs();
  const FitPipelineOptions options = Options();
  SplineDialectOptions dialect;
  CHECK(MakeDialectOptions(o.program, options, SplineDialect::kG1, 4, &dialect).ok());
  std::vector<RunFitResult> fits;
  for (std::size_t r = 0; r < p.plans.size(); ++r) {
    fits.push_back(AssembleRun(p.fitted_path.runs[r], p.plans[r], p.unblended[r]));
  }
  for (auto _ : state) {
    for (std::size_t r = 0; r < fits.size(); ++r) {
      RunOutput out;
      CHECK(BuildRunOutput(o.program, r, fits[r], options, dialect, &out).ok());
      benchmark::DoNotOptimize(out.lines.data());
    }
  }
  PerPoint(state, RunPoints(o.program.toolpath));
}
BENCHMARK(BM_RunOutput)->Unit(benchmark::kMillisecond);

// The whole program's text with the fitted first runs replaced, written
// atomically to /tmp.
void BM_WriteProgram(benchmark::State& state) {
  const Outputs& o = PrepareOutputs();
  RunLineReplacements replacements;
  for (std::size_t r = 0; r < o.runs.size(); ++r) replacements[r] = o.runs[r].lines;
  for (auto _ : state) {
    std::string text;
    CHECK(WriteProgramToString(Corpus(), replacements, &text).ok());
    CHECK(WriteFileAtomically("/tmp/tpfit_bench_write.nc", text).ok());
  }
  PerPoint(state, RunPoints(Corpus().toolpath));
}
BENCHMARK(BM_WriteProgram)->Unit(benchmark::kMillisecond);

void EndToEnd(benchmark::State& state, const std::string& file, double tolerance_mm,
              int threads) {
  const double cpu0 = bench::ProcessCpuSeconds();
  bench::EndToEndStats stats;
  for (auto _ : state) {
    stats = bench::ReadFitAndWrite(bench::DataFile(file), tolerance_mm, threads, 0,
                                   "/tmp/tpfit_bench_e2e.nc");
  }
  PerPoint(state, stats.g1_points);
  const double cpu = (bench::ProcessCpuSeconds() - cpu0) / state.iterations();
  state.counters["cpu_s"] = cpu;
  state.counters["pts/cpu_s"] = stats.g1_points / cpu;
  state.counters["violations"] = static_cast<double>(stats.violations);
  state.counters["max_dev_mm"] = stats.max_deviation_mm;
  state.counters["ctrl_pts"] = static_cast<double>(stats.control_points);
  state.counters["peak_rss_mb"] = bench::PeakRssMb();
}

void RegisterAll() {
  for (const std::string& name : FitterNames()) {
    benchmark::RegisterBenchmark(("BM_Fitter/" + name).c_str(), BM_Fitter, name)
        ->Unit(benchmark::kMillisecond);
  }
  const char* const files[] = {"gsender_mb31_relief_raster.nc",
                               "linuxcnc_stellabee_raster_finish_inch.ngc",
                               "camotics_tiger_relief_raster.nc"};
  for (const char* file : files) {
    for (const double tol : {0.01, 0.001}) {
      benchmark::RegisterBenchmark(
          ("BM_EndToEnd/" + std::string(file) + "/" + (tol == 0.01 ? "0.01mm" : "0.001mm")).c_str(),
          EndToEnd, std::string(file), tol, 0)
          ->Unit(benchmark::kSecond)
          ->UseRealTime()
          ->Iterations(1);
    }
  }
  for (const int threads : {1, 2}) {
    benchmark::RegisterBenchmark(("BM_Threads/" + std::to_string(threads)).c_str(), EndToEnd,
                                 std::string(kLargest), kToleranceMm, threads)
        ->Unit(benchmark::kSecond)
        ->UseRealTime()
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
