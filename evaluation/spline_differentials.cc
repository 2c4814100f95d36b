#include "evaluation/spline_differentials.h"

#include <cmath>

#include "evaluation/spline_sampling.h"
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

Vector3d MeanDirection(const Vector3d& a, const Vector3d& b) {
  const Vector3d m = a + b;
  return m.norm() > 1e-12 ? Vector3d(m.normalized()) : Vector3d::Zero();
}

StationValues Mean(const StationValues& a, const StationValues& b) {
  StationValues m;
  m.k = 0.5 * (a.k + b.k);
  m.dkds = 0.5 * (a.dkds + b.dkds);
  m.tau = 0.5 * (a.tau + b.tau);  // NaN when either side has no osculating plane
  m.jerk = 0.5 * (a.jerk + b.jerk);
  m.t = MeanDirection(a.t, b.t);
  m.b = (a.b.isZero() || b.b.isZero()) ? Vector3d::Zero() : MeanDirection(a.b, b.b);
  return m;
}

}  // namespace

DifferentialSamples ComputeSplineDifferentials(const std::vector<BSplineCurve>& curves,
                                               const EvaluationOptions& options) {
  DifferentialSamples out;
  double s_offset = 0.0;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const BSplineCurve& curve = curves[c];
    const SplineStations st = SampleSplineStations(curve, options.spline_samples_per_span,
                                                   options.spline_max_spacing_mm);
    // A join station is kept once: skip this curve's start when a previous
    // curve already ended there.
    const std::size_t first = out.size() > 0 ? 1 : 0;
    for (std::size_t i = first; i < st.u.size(); ++i) {
      Vector3d d[4];
      curve.EvaluateDerivatives(st.u[i], 3, d);
      StationValues v = FrenetValues(d, options.min_curvature_per_mm);
      // At an interior knot d3 (and for non-C2 curves d2) is one-sided: the
      // station gets the mean of both sides, so that reversing the curve
      // gives the same values.
      const bool interior_knot = i > 0 && i + 1 < st.u.size() && st.span[i + 1] != st.span[i];
      if (interior_knot) {
        Vector3d left[4];
        SpanDerivatives(curve, FindSpan(curve.knots, curve.degree, 0.5 * (st.u[i - 1] + st.u[i])),
                        st.u[i], 3, left);
        v = Mean(v, FrenetValues(left, options.min_curvature_per_mm));
      }
      out.points_mm.push_back(d[0]);
      out.source_index.push_back(c);
      out.s_mm.push_back(s_offset + st.s_mm[i]);
      out.curvature_per_mm.push_back(v.k);
      out.dkds_per_mm2.push_back(v.dkds);
      out.torsion_per_mm.push_back(v.tau);
      out.jerk_per_mm2.push_back(v.jerk);
      out.tangent.push_back(v.t);
      out.binormal.push_back(v.b);
    }
    s_offset += st.s_mm.back();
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
