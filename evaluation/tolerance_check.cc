#include "evaluation/tolerance_check.h"

#include <algorithm>
#include <glog/logging.h>
#include <limits>
#include <memory>

#include "geometry/curve_distance_query.h"

namespace tpfit {
namespace {

// Pieces searched on either side of the previous nearest piece.
constexpr int kPieceWindow = 2;

}  // namespace

ToleranceCheck CheckTolerance(const std::vector<BSplineCurve>& curves,
                              const std::vector<Eigen::Vector3d>& points, double tolerance_mm,
                              std::vector<double>* deviations) {
  CHECK(!curves.empty() || points.empty()) << "points but no output curves";
  ToleranceCheck check;
  check.tolerance_mm = tolerance_mm;
  std::vector<std::unique_ptr<CurveDistanceQuery>> queries;
  queries.reserve(curves.size());
  for (const BSplineCurve& c : curves) queries.push_back(std::make_unique<CurveDistanceQuery>(c));
  if (deviations != nullptr) deviations->assign(points.size(), 0.0);
  const int n = static_cast<int>(curves.size());
  int current = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    int best_piece = current;
    const auto consider = [&](int k) {
      const double d = queries[k]->Project(points[i]).distance_mm;
      if (d < best) {
        best = d;
        best_piece = k;
      }
    };
    for (int k = std::max(0, current - kPieceWindow); k <= std::min(n - 1, current + kPieceWindow);
         ++k) {
      consider(k);
    }
    if (best > tolerance_mm) {
      for (int k = 0; k < n; ++k) consider(k);
    }
    current = best_piece;
    if (deviations != nullptr) (*deviations)[i] = best;
    sum += best;
    if (best > check.max_deviation_mm) {
      check.max_deviation_mm = best;
      check.worst_point = i;
    }
    if (best > tolerance_mm) ++check.violations;
  }
  check.points_checked = points.size();
  check.mean_deviation_mm = points.empty() ? 0.0 : sum / points.size();
  return check;
}

void MergeToleranceCheck(const ToleranceCheck& part, ToleranceCheck* total) {
  const std::size_t n = total->points_checked + part.points_checked;
  if (n > 0) {
    total->mean_deviation_mm = (total->mean_deviation_mm * total->points_checked +
                                part.mean_deviation_mm * part.points_checked) /
                               n;
  }
  if (part.max_deviation_mm > total->max_deviation_mm) {
    total->max_deviation_mm = part.max_deviation_mm;
    total->worst_point = total->points_checked + part.worst_point;
  }
  total->points_checked = n;
  total->violations += part.violations;
  total->tolerance_mm = std::max(total->tolerance_mm, part.tolerance_mm);
}

}  // namespace tpfit
