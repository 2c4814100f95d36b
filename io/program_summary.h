#pragma once
// What a read program holds, as `tpfit inspect` reports it: block and move
// counts, units, G1 runs and extents. A pure function of the Program.

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <string>

#include "io/program.h"

namespace tpfit {

struct ProgramSummary {
  std::size_t blocks = 0;
  LengthUnits units = LengthUnits::kMillimetre;  // at the first motion
  bool mixed_units = false;
  std::size_t rapid_moves = 0;      // G0
  std::size_t linear_moves = 0;     // G1 (refittable or not)
  std::size_t arc_moves = 0;        // G2 + G3
  std::size_t other_moves = 0;      // G28/G30, G53, probes
  std::size_t g1_runs = 0;          // ToolPath::runs
  std::size_t g1_run_moves = 0;     // moves inside runs
  std::size_t g1_points = 0;        // points of all runs (moves + one start per run)
  std::size_t pass_through_blocks = 0;
  std::size_t notes = 0;
  // Extents of every known coordinate of every move's start and end, in mm
  // (arcs by their end points only). Empty (min > max) when nothing is known.
  Eigen::Vector3d min_mm = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max_mm = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
};

ProgramSummary Summarise(const Program& program);

const char* UnitsName(LengthUnits units);  // "mm" or "inch"

}  // namespace tpfit
