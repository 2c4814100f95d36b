#include "io/dialects/run_format.h"

#include <algorithm>
#include <cmath>

namespace tpfit {
namespace {

int AxisIndex(char letter) {
  return letter == 'X' ? 0 : letter == 'Y' ? 1 : letter == 'Z' ? 2 : -1;
}

// Digits after the point of a printed number ("-1.250" -> 3; spaces, which
// rs274 allows inside numbers, are not digits).
int DecimalsOf(std::string_view number) {
  const std::size_t point = number.find('.');
  if (point == std::string_view::npos) return 0;
  int digits = 0;
  for (std::size_t i = point + 1; i < number.size(); ++i) {
    if (number[i] >= '0' && number[i] <= '9') ++digits;
  }
  return digits;
}

// The fewest decimals that print `value` back to itself (up to the round-off
// of a unit conversion), at most kMaxPrintedDecimals.
int ExactDecimals(double value) {
  const double slack = 1e-9 * std::max(1.0, std::abs(value));
  for (int d = 0; d < kMaxPrintedDecimals; ++d) {
    if (std::abs(RoundToDecimals(value, d) - value) <= slack) return d;
  }
  return kMaxPrintedDecimals;
}

}  // namespace

int RunInputDecimals(const Program& program, const G1Run& run) {
  int decimals = 0;
  for (std::size_t b = run.first_block; b <= run.last_block; ++b) {
    const Block& block = program.blocks[b];
    for (const Word& word : program.WordsOf(block)) {
      if (AxisIndex(word.letter) >= 0) {
        decimals = std::max(decimals, DecimalsOf(block.NumberText(word)));
      }
    }
  }
  // The end may keep on an axis the run does not name a value read before
  // it: found from the value itself, not by searching the text back (which
  // could cost the whole program for every run). The start is not printed.
  const Eigen::Vector3d& end = run.points_mm.back();
  for (int a = 0; a < 3; ++a) {
    decimals = std::max(decimals, ExactDecimals(FromMillimetres(end[a], run.units)));
  }
  return decimals;
}

GcodeFormat RunOutputFormat(const Program& program, const G1Run& run,
                            const GcodeFormat& program_format) {
  GcodeFormat format = program_format;
  format.units = run.units;
  if (run.units == LengthUnits::kInch && program_format.units == LengthUnits::kMillimetre) {
    format.coordinate_decimals += 2;
  }
  format.coordinate_decimals = std::min(
      kMaxPrintedDecimals,
      std::max(format.coordinate_decimals, RunInputDecimals(program, run)));
  return format;
}

}  // namespace tpfit
