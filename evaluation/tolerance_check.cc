#include "evaluation/tolerance_check.h"

#include <algorithm>
#include <glog/logging.h>
#include <limits>
#include <memory>

#include "geometry/curve_distance_query.h"
#include "geometry/curve_polyline_bound.h"
#include "geometry/curve_progress.h"

namespace tpfit {
namespace {

// Pieces searched on either side of the previous nearest piece.
constexpr int kPieceWindow = 2;
// The certificate's (b) maximum is proven to within this (mm).
constexpr double kPathResolutionMm = 1e-6;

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
  CheckPathInsideBand(curves, points, tolerance_mm, &check);
  return check;
}

void CheckPathInsideBand(const std::vector<BSplineCurve>& curves,
                         const std::vector<Eigen::Vector3d>& points, double tolerance_mm,
                         ToleranceCheck* check) {
  check->curves_checked = curves.size();
  check->path_violations = 0;
  check->path_max_deviation_mm = 0.0;
  check->worst_curve = 0;
  check->backward_curves = 0;
  if (points.empty() || curves.empty()) return;
  const PolylineDistanceField field(points);
  CurvePolylineBoundOptions options;
  options.resolution_mm = kPathResolutionMm;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    // Below the maximum already proven a curve cannot change the result,
    // except by a violation, which the tolerance floor still resolves.
    const double floor = std::min(check->path_max_deviation_mm, tolerance_mm);
    const CurvePolylineBound b = field.BoundCurve(curves[k], options, tolerance_mm, floor);
    if (b.upper_bound_mm > tolerance_mm) ++check->path_violations;
    if (b.upper_bound_mm > check->path_max_deviation_mm) {
      check->path_max_deviation_mm = b.upper_bound_mm;
      check->worst_curve = k;
    }
    // Within the band every curve point has a segment within the tolerance;
    // outside it the curve is a violation already, and a point with no
    // segment near counts as running backwards too.
    if (FirstBackwardParameter(curves[k], field, tolerance_mm)) {
      ++check->backward_curves;
    }
  }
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
  if (part.path_max_deviation_mm > total->path_max_deviation_mm) {
    total->path_max_deviation_mm = part.path_max_deviation_mm;
    total->worst_curve = total->curves_checked + part.worst_curve;
  }
  total->curves_checked += part.curves_checked;
  total->path_violations += part.path_violations;
  total->backward_curves += part.backward_curves;
  total->tolerance_mm = std::max(total->tolerance_mm, part.tolerance_mm);
}

}  // namespace tpfit
