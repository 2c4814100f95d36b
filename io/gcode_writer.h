#pragma once
// Writes a program back. Blocks that are not replaced are copied verbatim
// with their original line endings, and the final-newline state is kept, so
// writing an unmodified program reproduces its file byte for byte.
//
// A G1 run (ToolPath::runs[k]) can be replaced, either by text lines (any
// dialect) or by points that are printed as G1 blocks in the program's own
// units (inch programs print inches).

#include <Eigen/Core>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "base/status.h"
#include "io/program.h"

namespace tpfit {

// New moves for one G1 run. The run's start (ToolPath::runs[k].points_mm[0])
// is not repeated: points_mm are the END points of the new G1 moves, in mm,
// and the last one must be the run's original end point (within half a unit
// of the last printed decimal), so that the rest of the program is unchanged.
struct G1Replacement {
  std::vector<Eigen::Vector3d> points_mm;
  std::vector<double> feed_mm_per_min;  // one per point
  // Printed as `(text)` lines before the moves; `(` and `)` in the text are
  // replaced by `[` and `]`.
  std::vector<std::string> header_comments;
};

struct WriterOptions {
  int decimals_mm = 4;    // digits after the point for coordinates in G21 programs
  int decimals_inch = 5;  // digits after the point for coordinates in G20 programs
  int feed_decimals = 1;  // digits after the point for F (program units per minute)
  bool trim_trailing_zeros = true;  // "X1.5" rather than "X1.5000"
  bool omit_unchanged_axes = true;  // print only the axes whose printed value changed
  bool repeat_g1 = false;           // print "G1" on every block, not only the first

  bool IsValid(std::string* why) const;
};

// Replacement text for runs: run index -> lines (without line endings),
// written with the program's dominant line ending.
using RunLineReplacements = std::map<std::size_t, std::vector<std::string>>;
using RunG1Replacements = std::map<std::size_t, G1Replacement>;

// The program text with the given runs replaced by text lines.
[[nodiscard]] Status WriteProgramToString(const Program& program,
                                          const RunLineReplacements& replacements,
                                          std::string* out);

// The G1 blocks that replace run `run_index` (checked against the run).
[[nodiscard]] Status FormatG1Replacement(const Program& program, std::size_t run_index,
                                         const G1Replacement& replacement,
                                         const WriterOptions& options,
                                         std::vector<std::string>* lines);

// The program text with the given runs replaced by G1 moves.
[[nodiscard]] Status WriteProgramToString(const Program& program,
                                          const RunG1Replacements& replacements,
                                          const WriterOptions& options, std::string* out);

// The same, written atomically (temp file + rename) to `path`.
[[nodiscard]] Status WriteProgramFile(const Program& program, const RunG1Replacements& replacements,
                                      const WriterOptions& options, const std::string& path);

// `value` with `decimals` digits after the point; trailing zeros (and a
// trailing point) dropped when `trim`, and never "-0".
std::string FormatNumber(double value, int decimals, bool trim);

}  // namespace tpfit
