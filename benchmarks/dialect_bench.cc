// Throughput of the "g1" output dialect: fitted cubic splines re-discretised
// into G1 text lines at chord tolerance 0.001 mm and 0.005 mm. Counters:
// output_points/s (G1 lines written) and splines/s (input pieces).

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/dialects/g1_dialect.h"

namespace tpfit {
namespace {

constexpr int kPieces = 64;
constexpr int kControlPointsPerPiece = 40;

// Wavy planar-ish cubics, 200 mm long, amplitude 5 mm, pitch 25 mm, with a
// slow Z ramp and non-uniform knots: a stand-in for a fitted finishing pass.
std::vector<SplinePiece> MakePieces() {
  std::vector<SplinePiece> pieces;
  for (int k = 0; k < kPieces; ++k) {
    SplinePiece piece;
    piece.feed_mm_per_min = 1500.0;
    BSplineCurve& c = piece.curve;
    c.degree = 3;
    const int n = kControlPointsPerPiece;
    c.knots.assign(4, 0.0);
    double u = 0.0;
    for (int i = 0; i < n - 4; ++i) {
      u += 1.0 + 0.5 * std::sin(0.7 * i + k);
      c.knots.push_back(u);
    }
    u += 1.0;
    for (int i = 0; i < 4; ++i) c.knots.push_back(u);
    for (int i = 0; i < n; ++i) {
      const double x = 200.0 * i / (n - 1);
      c.control_points.emplace_back(x, 5.0 * std::sin(2.0 * M_PI * x / 25.0) + 10.0 * k,
                                    -0.01 * x);
    }
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

void BM_G1Dialect(benchmark::State& state) {
  const std::vector<SplinePiece> pieces = MakePieces();
  G1DialectOptions options;
  options.chord_tolerance_mm = state.range(0) * 1e-3;
  const GcodeFormat format;
  std::size_t points = 0;
  for (auto _ : state) {
    const std::vector<std::string> lines = WriteG1Dialect(pieces, options, format);
    points += lines.size();
    benchmark::DoNotOptimize(lines.data());
  }
  state.counters["output_points/s"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
  state.counters["splines/s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * pieces.size()), benchmark::Counter::kIsRate);
  state.counters["points_per_spline"] =
      static_cast<double>(points) / (state.iterations() * pieces.size());
  state.SetLabel("chord tolerance " + std::to_string(state.range(0)) + " um");
}
BENCHMARK(BM_G1Dialect)->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond);

// The cut parameters alone (no text), to separate geometry from printing.
void BM_G1CutParameters(benchmark::State& state) {
  const std::vector<SplinePiece> pieces = MakePieces();
  G1DialectOptions options;
  options.chord_tolerance_mm = state.range(0) * 1e-3;
  std::size_t points = 0;
  for (auto _ : state) {
    for (const SplinePiece& p : pieces) {
      const std::vector<double> cuts = G1CutParameters(p.curve, options);
      points += cuts.size() - 1;
      benchmark::DoNotOptimize(cuts.data());
    }
  }
  state.counters["output_points/s"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_G1CutParameters)->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tpfit

BENCHMARK_MAIN();
