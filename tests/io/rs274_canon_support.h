#pragma once
// Test support: reads LinuxCNC `rs274 -g` canonical-command text and compares
// the motion commands with the moves our reader produced.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "io/program.h"

namespace tpfit::testing {

// One STRAIGHT_TRAVERSE, STRAIGHT_FEED or ARC_FEED, in the program units
// active when it was printed (rs274 prints 4 decimals).
struct CanonMove {
  enum class Kind { kTraverse, kFeed, kArc };
  Kind kind = Kind::kFeed;
  int n = -1;  // the source N number, -1 when the block had none
  Eigen::Vector3d end = Eigen::Vector3d::Zero();  // X, Y, Z
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // arcs: the in-plane axes only
  int rotation = 0;  // arcs: -turns for G2, +turns for G3
  LengthUnits units = LengthUnits::kMillimetre;
  Plane plane = Plane::kXY;
};

// rs274 prints %.4f in program units: the largest rounding error.
constexpr double kCanonRounding = 0.5e-4;
// Our own floating-point noise on top of that (program units).
constexpr double kCanonSlack = 1e-7;

std::vector<CanonMove> ParseCanon(const std::string& text);

// Compares `moves` (only G0/G1/G2/G3 moves, kOther ones are skipped) with
// `canon`. With `match_by_line`, a move of the block on source line L is
// matched to the canon command whose N number is L (the file was fed to
// rs274 with every line numbered N<line>); otherwise both lists are matched
// in order. Axes our reader left unknown are not compared. Returns the
// number of moves compared; appends a description of each mismatch (at
// most `max_errors`) to `errors`.
std::size_t CompareWithCanon(const Program& program, const std::vector<CanonMove>& canon,
                             bool match_by_line, std::vector<std::string>* errors,
                             std::size_t max_errors = 20);

// The text with every line numbered N<line> (an existing leading N word is
// replaced; `%` lines are left alone), LF line endings.
std::string NumberLinesForRs274(const std::string& text);

}  // namespace tpfit::testing
