#pragma once
// Helpers over `tpfit fit` outputs: fitting a file through the binary,
// grouping a program's blocks into G1-run and other text, and the printed
// coordinate precision of a program.

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

#include "io/program.h"
#include "tests/reliability/run_tpfit_support.h"

namespace tpfit::testing {

// Runs `tpfit fit input --tolerance T -o output` plus `extra` arguments.
ChildResult FitWithBinary(const std::filesystem::path& input, double tolerance_mm,
                          const std::filesystem::path& output,
                          const std::vector<std::string>& extra = {},
                          double timeout_seconds = 600.0);

// The raw text of every block that is not part of a G1 run, in order,
// leaving out tpfit's own header comments "(tpfit ...)".
std::vector<std::string> NonG1BlockTexts(const Program& program);

// The largest distance (mm) printing with `decimals` can move a point of a
// program in `units` (half a unit in the last place on each of 3 axes).
double PrintedRoundOffMm(int decimals, LengthUnits units);

// Length of the polyline through `points` (mm).
double PolylineLength(const std::vector<Eigen::Vector3d>& points);

// Exact distance from `p` to the segment [a, b].
double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b);

// Exact distance from `p` to the polyline through `vertices` (brute force).
double PointPolylineDistance(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& vertices);

}  // namespace tpfit::testing
