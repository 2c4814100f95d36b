#include "evaluation/path_metrics.h"

#include <algorithm>
#include <cmath>

#include "evaluation/features.h"

namespace tpfit {
namespace {

void Max(double value, double* m) {
  if (std::isfinite(value)) *m = std::max(*m, value);
}

}  // namespace

PathMetrics ComputeDifferentialMetrics(const DifferentialSamples& samples,
                                       const EvaluationOptions& options) {
  PathMetrics m;
  const std::size_t n = samples.size();
  m.num_points = n;
  if (n == 0) return m;
  m.length_mm = samples.s_mm.back() - samples.s_mm.front();
  double integral_k = 0.0;
  int last_sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Max(samples.curvature_per_mm[i], &m.max_curvature_per_mm);
    Max(samples.jerk_per_mm2[i], &m.max_jerk_per_mm2);
    Max(std::abs(samples.torsion_per_mm[i]), &m.max_abs_torsion_per_mm);
    const double f = samples.dkds_per_mm2[i];
    if (std::isfinite(f) && std::abs(f) > options.dkds_sign_epsilon_per_mm2) {
      const int sign = f > 0.0 ? 1 : -1;
      if (last_sign != 0 && sign != last_sign) ++m.dkds_sign_changes;
      last_sign = sign;
    }
    if (i == 0) continue;
    const double ds = samples.s_mm[i] - samples.s_mm[i - 1];
    const double k0 = samples.curvature_per_mm[i - 1], k1 = samples.curvature_per_mm[i];
    if (std::isfinite(k0) && std::isfinite(k1)) {
      integral_k += 0.5 * (k0 + k1) * ds;
      m.curvature_defined_length_mm += ds;
    }
    const double f0 = samples.dkds_per_mm2[i - 1];
    if (std::isfinite(f0) && std::isfinite(f)) {
      m.integral_abs_dkds_per_mm += 0.5 * (std::abs(f0) + std::abs(f)) * ds;
    }
  }
  if (m.curvature_defined_length_mm > 0.0) {
    m.mean_curvature_per_mm = integral_k / m.curvature_defined_length_mm;
  } else if (n == 3 && std::isfinite(samples.curvature_per_mm[1])) {
    m.mean_curvature_per_mm = samples.curvature_per_mm[1];
  }
  return m;
}

void CountFeatures(const std::vector<std::uint8_t>& flags, PathMetrics* metrics) {
  for (std::uint8_t f : flags) {
    if (f & kFeatureCorner) ++metrics->num_corners;
    if (f & kFeatureHardBreak) ++metrics->num_hard_breaks;
    if (f & kFeatureC2Discontinuity) ++metrics->num_c2_discontinuities;
    if (f & kFeatureInflexionMath) ++metrics->num_inflexions_math;
    if (f & kFeatureInflexionEngineering) ++metrics->num_inflexions_engineering;
  }
}

PathMetrics CombineMetrics(const std::vector<PathMetrics>& runs) {
  PathMetrics t;
  double integral_k = 0.0;
  for (const PathMetrics& r : runs) {
    t.num_points += r.num_points;
    t.length_mm += r.length_mm;
    t.max_curvature_per_mm = std::max(t.max_curvature_per_mm, r.max_curvature_per_mm);
    integral_k += r.mean_curvature_per_mm * r.curvature_defined_length_mm;
    t.curvature_defined_length_mm += r.curvature_defined_length_mm;
    t.integral_abs_dkds_per_mm += r.integral_abs_dkds_per_mm;
    t.dkds_sign_changes += r.dkds_sign_changes;
    t.max_jerk_per_mm2 = std::max(t.max_jerk_per_mm2, r.max_jerk_per_mm2);
    t.max_abs_torsion_per_mm = std::max(t.max_abs_torsion_per_mm, r.max_abs_torsion_per_mm);
    t.num_corners += r.num_corners;
    t.num_hard_breaks += r.num_hard_breaks;
    t.num_c2_discontinuities += r.num_c2_discontinuities;
    t.num_c2_discontinuities_own_bar += r.num_c2_discontinuities_own_bar;
    t.num_inflexions_math += r.num_inflexions_math;
    t.num_inflexions_engineering += r.num_inflexions_engineering;
    t.num_knot_c2_breaks += r.num_knot_c2_breaks;
    t.max_knot_curvature_jump_per_mm =
        std::max(t.max_knot_curvature_jump_per_mm, r.max_knot_curvature_jump_per_mm);
    t.cycle_time_s += r.cycle_time_s;
  }
  if (t.curvature_defined_length_mm > 0.0) {
    t.mean_curvature_per_mm = integral_k / t.curvature_defined_length_mm;
  }
  return t;
}

}  // namespace tpfit
