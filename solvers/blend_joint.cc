#include "solvers/blend_joint.h"

#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <sstream>

#include "geometry/arc_length.h"
#include "geometry/curve_distance_query.h"
#include "geometry/curve_operations.h"
#include "geometry/curve_polyline_bound.h"
#include "geometry/point_curve_distance.h"
#include "solvers/blend_inflexion.h"
#include "solvers/blend_spline_solver.h"

namespace tpfit {
namespace {

double MaxOf(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, x);
  return m;
}

// Step 1a-1d: half of the arc length between P_i and the reference point on
// one neighbour. `toward_end` = the joint is at the curve's end (left side).
double HalfReferenceLength(const BlendOptions& options, const BSplineCurve& curve,
                           double neighbour_u, bool toward_end) {
  const double a = toward_end ? neighbour_u : curve.StartParameter();
  const double b = toward_end ? curve.EndParameter() : neighbour_u;
  double reference = neighbour_u;
  if (a < b) {
    const std::vector<double> inflexions = CurvatureSignChanges(
        curve, a, b, options.inflexion_samples, options.curvature_floor_per_mm);
    if (!inflexions.empty()) reference = toward_end ? inflexions.back() : inflexions.front();
  }
  return 0.5 * std::abs(toward_end ? ArcLength(curve, reference, curve.EndParameter())
                                   : ArcLength(curve, curve.StartParameter(), reference));
}

struct Attempt {
  BlendSplineSolution solution;
  std::vector<Eigen::Vector3d> spanned;
  std::vector<Eigen::Vector3d> kept_left, kept_right;
};

}  // namespace

BlendResult BlendJoint(const BlendOptions& options, const BlendJointInput& in) {
  const auto clock_start = std::chrono::steady_clock::now();
  std::string why;
  DCHECK(options.IsValid(&why)) << why;  // validated at the boundary
  CHECK_GE(in.left_points.size(), 2u);
  CHECK_GE(in.right_points.size(), 2u);
  BlendResult result;
  auto finish = [&](BlendResult r) {
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start)
                    .count();
    return r;
  };

  const CurveDistanceQuery left_query(in.left);
  const CurveDistanceQuery right_query(in.right);
  // Foot parameters on their own neighbour of the points next to the joint:
  // P_{i-1}, P_{i+1}, and further out only as long as a point could still
  // fall inside the first (longest) blend. Points farther away keep their
  // distance to the untouched part of the neighbour and are not projected.
  const int nl = static_cast<int>(in.left_points.size());
  const int nr = static_cast<int>(in.right_points.size());
  std::vector<double> left_feet(nl, in.left.StartParameter());
  std::vector<double> right_feet(nr, in.right.EndParameter());
  left_feet[nl - 1] = in.left.EndParameter();
  right_feet[0] = in.right.StartParameter();
  left_feet[nl - 2] = left_query.Project(in.left_points[nl - 2]).parameter;
  right_feet[1] = right_query.Project(in.right_points[1]).parameter;
  // One arc-length table per neighbour serves every trim of every attempt.
  const ArcLengthTable left_table(in.left);
  const ArcLengthTable right_table(in.right);
  const double left_length = left_table.TotalLength();
  const double d0 = std::min(HalfReferenceLength(options, in.left, left_feet[nl - 2], true),
                             HalfReferenceLength(options, in.right, right_feet[1], false));
  if (!(d0 > 0.0)) {
    result.message = "no room for a blend (neighbour point at the joint); keep the G0 joint as HBP";
    return finish(result);
  }
  const double t1_first = left_table.ParameterAt(left_length - d0);
  const double t2_first = right_table.ParameterAt(d0);
  for (int i = nl - 2; i > 0 && left_feet[i] > t1_first; --i) {
    left_feet[i - 1] = left_query.Project(in.left_points[i - 1]).parameter;
  }
  for (int i = 1; i + 1 < nr && right_feet[i] < t2_first; ++i) {
    right_feet[i + 1] = right_query.Project(in.right_points[i + 1]).parameter;
  }

  // Direction (b) of the band: the blend against the input polyline of both
  // subsections (the trimmed neighbours are parts of curves already inside
  // it, so trimming cannot take them out).
  std::vector<Eigen::Vector3d> polyline = in.left_points;
  polyline.insert(polyline.end(), in.right_points.begin() + 1, in.right_points.end());
  const PolylineDistanceField band_field(polyline);
  CurvePolylineBoundOptions band_options;
  band_options.resolution_mm = 1e-3 * in.tolerance_mm;
  band_options.accept_below_mm = in.tolerance_mm;

  double d = d0;
  std::ostringstream log;
  for (int attempt = 0; attempt < options.max_attempts; ++attempt, d *= options.shrink_factor) {
    result.attempts = attempt + 1;
    const double t1 = left_table.ParameterAt(left_length - d);
    const double t2 = right_table.ParameterAt(d);
    if (!(t1 > in.left.StartParameter() && t1 < in.left.EndParameter() &&
          t2 > in.right.StartParameter() && t2 < in.right.EndParameter())) {
      log << "attempt " << attempt + 1 << ": trim parameters at the curve ends; ";
      break;
    }
    // The points between P_t1 and P_t2 (by foot parameter) are the blend's;
    // the others stay with the trimmed neighbours.
    Attempt at;
    BlendSplineInput blend_in;
    // Of the kept points only the nearest one on each side is re-checked
    // against the trimmed neighbour: trimming leaves the curve unchanged up
    // to t1, so a point whose foot is at or before t1 keeps its distance.
    for (int i = 0; i + 1 < nl; ++i) {
      if (left_feet[i] > t1) {
        blend_in.points.push_back(in.left_points[i]);
      } else if (i + 1 == nl - 1 || left_feet[i + 1] > t1) {
        at.kept_left.push_back(in.left_points[i]);
      }
    }
    blend_in.joint_index = static_cast<int>(blend_in.points.size());
    blend_in.points.push_back(in.left_points.back());
    for (int i = 1; i < nr; ++i) {
      if (right_feet[i] < t2) {
        blend_in.points.push_back(in.right_points[i]);
      } else if (right_feet[i - 1] < t2) {
        at.kept_right.push_back(in.right_points[i]);
      }
    }
    auto [left_trimmed, left_rest] = SplitCurve(in.left, t1);
    auto [right_rest, right_trimmed] = SplitCurve(in.right, t2);
    blend_in.start = CurveStateAt(left_trimmed, left_trimmed.EndParameter());
    blend_in.end = CurveStateAt(right_trimmed, right_trimmed.StartParameter());
    blend_in.tolerance_mm = in.tolerance_mm;
    at.solution = SolveBlendSpline(options, blend_in);

    // Step 3: independent distances.
    const double point_distance = MaxOf(DistancesToCurve(at.solution.curve, blend_in.points));
    const double band_distance =
        band_field.BoundCurve(at.solution.curve, band_options, in.tolerance_mm).upper_bound_mm;
    double kept_distance = 0.0;
    if (!at.kept_left.empty()) {
      kept_distance = std::max(kept_distance, MaxOf(DistancesToCurve(left_trimmed, at.kept_left)));
    }
    if (!at.kept_right.empty()) {
      kept_distance =
          std::max(kept_distance, MaxOf(DistancesToCurve(right_trimmed, at.kept_right)));
    }

    result.t1 = t1;
    result.t2 = t2;
    result.half_length_mm = d;
    result.blend = at.solution.curve;
    result.left_trimmed = left_trimmed;
    result.right_trimmed = right_trimmed;
    result.start_defect = MeasureG2Defect(blend_in.start, CurveStateAt(result.blend, 0.0),
                                          options.curvature_floor_per_mm);
    result.end_defect = MeasureG2Defect(CurveStateAt(result.blend, 1.0), blend_in.end,
                                        options.curvature_floor_per_mm);
    result.max_point_distance_mm = point_distance;
    result.max_band_distance_mm = band_distance;
    result.outer_iterations = at.solution.outer_iterations;
    result.inner_iterations += at.solution.inner_iterations;
    result.constraint_violation = at.solution.violation;

    if (band_distance > in.tolerance_mm) ++result.band_rejections;
    const bool within = point_distance <= in.tolerance_mm && band_distance <= in.tolerance_mm &&
                        kept_distance <= in.tolerance_mm;
    if (within && at.solution.converged) {
      result.usable = true;
      result.message = at.solution.message;
      return finish(result);
    }
    log << "attempt " << attempt + 1 << " (d = " << d << " mm): points " << point_distance
        << " mm, band " << band_distance << " mm, kept points " << kept_distance << " mm, "
        << at.solution.message << "; ";
  }
  result.usable = false;
  result.message = "blend failed after " + std::to_string(result.attempts) + " attempts: " +
                   log.str() + "keep the G0 joint as an HBP";
  return finish(result);
}

}  // namespace tpfit
