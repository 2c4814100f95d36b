#include "evaluation/spline_differentials.h"

#include <cmath>

#include "evaluation/spline_sampling.h"
#include "geometry/arc_length.h"
#include "geometry/bspline_kernel.h"

namespace tpfit {
namespace {

using Eigen::Vector3d;

// Derivatives 0..2 of `curve` at u evaluated on the polynomial of `span`
// (so that a knot can be approached from either side).
void SpanDerivatives(const BSplineCurve& curve, int span, double u, Vector3d* d) {
  EvaluateSpanDerivatives(curve.knots.data(), curve.degree, span, u,
                          &curve.control_points[span - curve.degree], 2, d);
}

}  // namespace

Vector3d CurvatureVector(const Vector3d& d1, const Vector3d& d2) {
  const double v2 = d1.squaredNorm();
  if (v2 == 0.0) return Vector3d::Zero();
  return d1.cross(d2).cross(d1) / (v2 * v2);
}

DifferentialSamples ComputeSplineDifferentials(const std::vector<BSplineCurve>& curves,
                                               const EvaluationOptions& options) {
  DifferentialSamples out;
  std::vector<double> s_all;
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
      const double v = d[1].norm();
      const Vector3d cr = d[1].cross(d[2]);
      const double cn = cr.norm();
      const double k = v > 0.0 ? cn / (v * v * v) : 0.0;
      double dkds = 0.0, tau = kUndefined;
      Vector3d b = Vector3d::Zero();
      if (v > 0.0) {
        if (k > options.min_curvature_per_mm) {
          dkds = (cr.dot(d[1].cross(d[3])) / (cn * v * v * v) - 3.0 * cn * d[1].dot(d[2]) / std::pow(v, 5)) / v;
          tau = cr.dot(d[3]) / (cn * cn);
          b = cr / cn;
        } else {
          dkds = d[1].cross(d[3]).norm() / std::pow(v, 4);
        }
      }
      const double t2 = std::isfinite(tau) ? tau * tau : 0.0;
      out.points_mm.push_back(d[0]);
      out.source_index.push_back(c);
      out.s_mm.push_back(s_offset + st.s_mm[i]);
      out.curvature_per_mm.push_back(k);
      out.dkds_per_mm2.push_back(dkds);
      out.torsion_per_mm.push_back(tau);
      out.jerk_per_mm2.push_back(std::sqrt(k * k * k * k + dkds * dkds + k * k * t2));
      out.tangent.push_back(v > 0.0 ? Vector3d(d[1] / v) : Vector3d::Zero());
      out.binormal.push_back(b);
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
          (CurvatureVector(right[1], right[2]) - CurvatureVector(left[1], left[2])).norm();
      jumps.push_back(j);
    }
    for (std::size_t b = 1; b + 1 < breaks.size(); ++b) {
      const double u = breaks[b];
      Vector3d left[3], right[3];
      SpanDerivatives(curve, FindSpan(curve.knots, curve.degree, breaks[b - 1]), u, left);
      SpanDerivatives(curve, FindSpan(curve.knots, curve.degree, u), u, right);
      KnotJump j;
      j.curve = c;
      j.u = u;
      j.s_mm = s_offset + ArcLength(curve, curve.StartParameter(), u);
      j.second_derivative_jump_mm = (right[2] - left[2]).norm();
      j.curvature_vector_jump_per_mm =
          (CurvatureVector(right[1], right[2]) - CurvatureVector(left[1], left[2])).norm();
      jumps.push_back(j);
    }
    s_offset += ArcLength(curve, curve.StartParameter(), curve.EndParameter());
  }
  return jumps;
}

}  // namespace tpfit
