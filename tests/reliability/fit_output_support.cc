#include "tests/reliability/fit_output_support.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tpfit::testing {

ChildResult FitWithBinary(const std::filesystem::path& input, double tolerance_mm,
                          const std::filesystem::path& output,
                          const std::vector<std::string>& extra, double timeout_seconds) {
  char tolerance[64];
  std::snprintf(tolerance, sizeof(tolerance), "%.17g", tolerance_mm);
  std::vector<std::string> args = {"fit", input.string(), "--tolerance", tolerance, "-o",
                                   output.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return RunTpfit(args, timeout_seconds);
}

std::vector<std::string> NonG1BlockTexts(const Program& program) {
  std::vector<bool> in_run(program.blocks.size(), false);
  for (const ToolPathItem& item : program.toolpath.items) {
    if (item.kind != ToolPathItem::Kind::kG1Run) continue;
    for (std::size_t b = item.first_block; b <= item.last_block; ++b) in_run[b] = true;
  }
  std::vector<std::string> texts;
  for (std::size_t b = 0; b < program.blocks.size(); ++b) {
    if (in_run[b]) continue;
    const std::string raw(program.blocks[b].raw);
    if (raw.rfind("(tpfit ", 0) == 0) continue;
    texts.push_back(raw);
  }
  return texts;
}

double PrintedRoundOffMm(int decimals, LengthUnits units) {
  const double half_ulp = 0.5 * std::pow(10.0, -decimals);
  return ToMillimetres(half_ulp, units) * std::sqrt(3.0);
}

double PolylineLength(const std::vector<Eigen::Vector3d>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double PointPolylineDistance(const Eigen::Vector3d& p,
                             const std::vector<Eigen::Vector3d>& vertices) {
  if (vertices.size() == 1) return (p - vertices[0]).norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    best = std::min(best, PointSegmentDistance(p, vertices[i - 1], vertices[i]));
  }
  return best;
}

}  // namespace tpfit::testing
