// G-code reading throughput on the largest corpus file: the parser alone and
// parser + machine state + tool path, in MB/s (bytes of G-code) and blocks/s
// or moves/s. Rates use CPU time (Google Benchmark's default), which is the
// fair figure on a shared machine.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>

#include "base/atomic_file.h"
#include "io/gcode_parser.h"
#include "io/gcode_reader.h"

namespace tpfit {
namespace {

const std::string& LargestCorpusFile() {
  static const std::string text = [] {
    std::string t;
    const Status status = ReadFile(TPFIT_DATA_DIR "/gcode/gsender_mb31_relief_raster.nc", &t);
    if (!status.ok()) {
      std::cerr << status.message() << "\n";
      std::exit(1);
    }
    return t;
  }();
  return text;
}

void SetRates(benchmark::State& state, const Program& program) {
  const auto n = static_cast<double>(state.iterations());
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * LargestCorpusFile().size()));
  state.counters["blocks/s"] = benchmark::Counter(n * program.blocks.size(),
                                                  benchmark::Counter::kIsRate);
  state.counters["moves/s"] = benchmark::Counter(n * program.moves.size(),
                                                 benchmark::Counter::kIsRate);
}

// The parser alone, reusing one Program (its buffers keep their capacity,
// as when a tool reads file after file).
void BM_ParseBlocks(benchmark::State& state) {
  const std::string& text = LargestCorpusFile();
  Program program;
  for (auto _ : state) {
    if (!ParseBlocks(text, "mb31", &program).ok()) state.SkipWithError("parse failed");
    benchmark::DoNotOptimize(program.blocks.data());
  }
  SetRates(state, program);
}
BENCHMARK(BM_ParseBlocks)->Unit(benchmark::kMillisecond);

// Parser + machine state + tool path, reusing one Program.
void BM_ReadProgram(benchmark::State& state) {
  const std::string& text = LargestCorpusFile();
  Program program;
  for (auto _ : state) {
    if (!ParseBlocks(text, "mb31", &program).ok() || !InterpretBlocks(&program).ok()) {
      state.SkipWithError("read failed");
    }
    benchmark::DoNotOptimize(program.toolpath.runs.data());
  }
  SetRates(state, program);
}
BENCHMARK(BM_ReadProgram)->Unit(benchmark::kMillisecond);

// The same through ReadProgramText with a fresh Program every time (all
// allocations and first-touch page faults included).
void BM_ReadProgramFresh(benchmark::State& state) {
  const std::string& text = LargestCorpusFile();
  Program last;
  for (auto _ : state) {
    Program program;
    if (!ReadProgramText(text, "mb31", &program).ok()) state.SkipWithError("read failed");
    benchmark::DoNotOptimize(program.toolpath.runs.data());
    state.PauseTiming();
    last = std::move(program);
    state.ResumeTiming();
  }
  SetRates(state, last);
}
BENCHMARK(BM_ReadProgramFresh)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tpfit

BENCHMARK_MAIN();
