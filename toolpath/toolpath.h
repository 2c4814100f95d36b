#pragma once
// The tool path model the algorithms see: the program's blocks grouped into
// maximal runs of consecutive G1 moves (the fitting units) and everything
// else (rapids, arcs, M codes, comments, G1 blocks that cannot be refitted),
// kept by block range so that it passes through verbatim and in order.
//
// All geometry is in millimetres; the program's own units are remembered so
// that a writer can print in them.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace tpfit {

enum class LengthUnits { kMillimetre, kInch };
enum class Plane { kXY, kZX, kYZ };  // G17, G18, G19

constexpr double kMillimetresPerInch = 25.4;

inline double ToMillimetres(double value, LengthUnits units) {
  return units == LengthUnits::kInch ? value * kMillimetresPerInch : value;
}
inline double FromMillimetres(double value_mm, LengthUnits units) {
  return units == LengthUnits::kInch ? value_mm / kMillimetresPerInch : value_mm;
}

// A maximal run of consecutive refittable G1 blocks. Block indices are
// 0-based positions in the parsed program's block list.
struct G1Run {
  std::size_t first_block = 0;  // the first G1 block of the run
  std::size_t last_block = 0;   // the last G1 block of the run (inclusive)
  // points_mm[0] is the position before first_block (the end of the previous
  // motion); points_mm[k] (k >= 1) is the end point of block first_block+k-1.
  std::vector<Eigen::Vector3d> points_mm;
  // feed_mm_per_min[k] is the feed of the move ending at points_mm[k+1].
  std::vector<double> feed_mm_per_min;
  LengthUnits units = LengthUnits::kMillimetre;  // program units during the run
  Plane plane = Plane::kXY;                      // active plane during the run

  std::size_t num_moves() const { return points_mm.empty() ? 0 : points_mm.size() - 1; }
};

// One ordered piece of the program: either a pass-through block range or a
// G1 run (by index into ToolPath::runs).
struct ToolPathItem {
  enum class Kind { kPassThrough, kG1Run };
  Kind kind = Kind::kPassThrough;
  std::size_t first_block = 0;
  std::size_t last_block = 0;  // inclusive
  std::size_t run_index = 0;   // valid when kind == kG1Run
};

struct ToolPath {
  std::string source_name;         // file name, for messages
  std::size_t num_blocks = 0;      // blocks in the program
  std::vector<ToolPathItem> items;  // cover blocks 0..num_blocks-1 in order, no overlap
  std::vector<G1Run> runs;

  std::size_t TotalG1Moves() const {
    std::size_t n = 0;
    for (const G1Run& r : runs) n += r.num_moves();
    return n;
  }
};

}  // namespace tpfit
