#include "evaluation/spline_differentials.h"

#include <cmath>

#include "geometry/arc_length.h"
#include "geometry/bspline_kernel.h"
#include "geometry/frenet.h"

namespace tpfit {
namespace {

using Eigen::Vector3d;

// Derivatives 0..2 of `curve` at u evaluated on the polynomial of `span`
// (so that a knot can be approached from either side).
void SpanDerivatives(const BSplineCurve& curve, int span, double u, int order, Vector3d* d) {
  EvaluateSpanDerivatives(curve.knots.data(), curve.degree, span, u,
                          &curve.control_points[span - curve.degree], order, d);
}

struct StationValues {
  double k = 0.0, dkds = 0.0, tau = kUndefined, jerk = 0.0;
  Vector3d t = Vector3d::Zero(), b = Vector3d::Zero();
};

// The formulas of the header from d[1..3].
StationValues FrenetValues(const Vector3d* d, double min_curvature_per_mm) {
  StationValues out;
  const double v = d[1].norm();
  if (v == 0.0) return out;
  const Vector3d cr = d[1].cross(d[2]);
  const double cn = cr.norm();
  out.k = cn / (v * v * v);
  out.t = d[1] / v;
  if (out.k > min_curvature_per_mm) {
    out.dkds = (cr.dot(d[1].cross(d[3])) / (cn * v * v * v) - 3.0 * cn * d[1].dot(d[2]) / std::pow(v, 5)) / v;
    out.tau = cr.dot(d[3]) / (cn * cn);
    out.b = cr / cn;
  } else {
    out.dkds = d[1].cross(d[3]).norm() / std::pow(v, 4);
  }
  const double t2 = std::isfinite(out.tau) ? out.tau * out.tau : 0.0;
  out.jerk = std::sqrt(out.k * out.k * out.k * out.k + out.dkds * out.dkds + out.k * out.k * t2);
  return out;
}

}  // namespace

DifferentialSamples ComputeSplineDifferentials(const std::vector<BSplineCurve>& curves,
                                               const Stations& stations,
                                               const EvaluationOptions& options) {
  const std::size_t n = stations.points_mm.size();
  DifferentialSamples out;
  out.Resize(n);
  out.points_mm = stations.points_mm;
  out.source_index = stations.source_index;
  out.s_mm = CumulativeChordLength(stations.points_mm);
  for (std::size_t i = 0; i < n; ++i) {
    Vector3d d[4];
    curves[stations.source_index[i]].EvaluateDerivatives(stations.u[i], 3, d);
    const StationValues v = FrenetValues(d, options.min_curvature_per_mm);
    out.curvature_per_mm[i] = v.k;
    out.dkds_per_mm2[i] = v.dkds;
    out.torsion_per_mm[i] = v.tau;
    out.jerk_per_mm2[i] = v.jerk;
    out.tangent[i] = v.t;
    out.binormal[i] = v.b;
  }
  return out;
}

std::vector<KnotJump> MeasureKnotJumps(const std::vector<BSplineCurve>& curves) {
  std::vector<KnotJump> jumps;
  double s_offset = 0.0;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const BSplineCurve& curve = curves[c];
    const std::vector<double> breaks = curve.Breakpoints();
    // Arc length at each breakpoint, from the span lengths (one pass).
    const std::vector<double> span_lengths = SpanArcLengths(curve);
    std::vector<double> s_break(breaks.size(), 0.0);
    for (std::size_t b = 1; b < breaks.size(); ++b) s_break[b] = s_break[b - 1] + span_lengths[b - 1];
    if (c > 0) {
      Vector3d left[3], right[3];
      const BSplineCurve& prev = curves[c - 1];
      prev.EvaluateDerivatives(prev.EndParameter(), 2, left);
      curve.EvaluateDerivatives(curve.StartParameter(), 2, right);
      KnotJump j;
      j.curve = c;
      j.u = curve.StartParameter();
      j.s_mm = s_offset;
      j.is_join = true;
      j.second_derivative_jump_mm = (right[2] - left[2]).norm();
      j.curvature_vector_jump_per_mm =
          (CurvatureVector<double>(right[1], right[2]) - CurvatureVector<double>(left[1], left[2])).norm();
      jumps.push_back(j);
    }
    for (std::size_t b = 1; b + 1 < breaks.size(); ++b) {
      const double u = breaks[b];
      Vector3d left[3], right[3];
      SpanDerivatives(curve, FindSpan(curve.knots, curve.degree, breaks[b - 1]), u, 2, left);
      SpanDerivatives(curve, FindSpan(curve.knots, curve.degree, u), u, 2, right);
      KnotJump j;
      j.curve = c;
      j.u = u;
      j.s_mm = s_offset + s_break[b];
      j.second_derivative_jump_mm = (right[2] - left[2]).norm();
      j.curvature_vector_jump_per_mm =
          (CurvatureVector<double>(right[1], right[2]) - CurvatureVector<double>(left[1], left[2])).norm();
      jumps.push_back(j);
    }
    s_offset += s_break.back();
  }
  return jumps;
}

}  // namespace tpfit
