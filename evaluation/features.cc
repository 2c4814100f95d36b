#include "evaluation/features.h"

#include <algorithm>
#include <cmath>

namespace tpfit {
namespace {

constexpr double kFlipDotTolerance = 1e-9;

}  // namespace

std::vector<std::size_t> FindCornersByTurningAngle(const std::vector<Eigen::Vector3d>& points_mm,
                                                   double corner_angle_rad) {
  std::vector<std::size_t> corners;
  const double cos_limit = std::cos(corner_angle_rad);
  for (std::size_t i = 1; i + 1 < points_mm.size(); ++i) {
    const Eigen::Vector3d a = points_mm[i] - points_mm[i - 1];
    const Eigen::Vector3d b = points_mm[i + 1] - points_mm[i];
    const double na = a.norm(), nb = b.norm();
    if (na == 0.0 || nb == 0.0) continue;
    if (a.dot(b) / (na * nb) < cos_limit) corners.push_back(i);
  }
  return corners;
}

double C2CandidateBar(const std::vector<double>& dkds_per_mm2) {
  double sum = 0.0;
  std::size_t count = 0;
  for (double f : dkds_per_mm2) {
    if (std::isfinite(f)) {
      sum += std::abs(f);
      ++count;
    }
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

std::vector<std::size_t> FindC2Discontinuities(const std::vector<double>& dkds_per_mm2,
                                               const EvaluationOptions& options) {
  return FindC2DiscontinuitiesAbove(dkds_per_mm2, options, C2CandidateBar(dkds_per_mm2));
}

std::vector<std::size_t> FindC2DiscontinuitiesAbove(const std::vector<double>& dkds_per_mm2,
                                                    const EvaluationOptions& options,
                                                    double candidate_bar_per_mm2) {
  const std::size_t n = dkds_per_mm2.size();
  std::vector<std::size_t> found;
  const std::size_t h = static_cast<std::size_t>(options.c2_half_window_points);
  for (std::size_t i = 0; i < n; ++i) {
    const double f = std::abs(dkds_per_mm2[i]);
    if (!std::isfinite(f) || f <= candidate_bar_per_mm2 || f <= options.c2_min_dkds_per_mm2) {
      continue;
    }
    const std::size_t lo = i >= h ? i - h : 0;
    const std::size_t hi = std::min(n - 1, i + h);
    double local_sum = 0.0;
    std::size_t local_count = 0;
    bool is_max = true;
    for (std::size_t j = lo; j <= hi; ++j) {
      if (j == i || !std::isfinite(dkds_per_mm2[j])) continue;
      const double g = std::abs(dkds_per_mm2[j]);
      local_sum += g;
      ++local_count;
      // Ties go to the earlier station so that a plateau yields one point.
      if (g > f || (g == f && j < i)) is_max = false;
    }
    if (!is_max) continue;
    const double local_mean = local_count > 0 ? local_sum / static_cast<double>(local_count) : 0.0;
    if (f > options.c2_factor * local_mean) found.push_back(i);
  }
  return found;
}

namespace {

// Mean signed curvature (sign relative to `reference`) of the stations with
// defined binormal whose arc length lies in [s_lo, s_hi].
double MeanSignedCurvature(const DifferentialSamples& samples, const Eigen::Vector3d& reference,
                           double s_lo, double s_hi) {
  const auto begin = std::lower_bound(samples.s_mm.begin(), samples.s_mm.end(), s_lo);
  const auto end = std::upper_bound(samples.s_mm.begin(), samples.s_mm.end(), s_hi);
  double sum = 0.0;
  std::size_t count = 0;
  for (auto it = begin; it != end; ++it) {
    const std::size_t j = static_cast<std::size_t>(it - samples.s_mm.begin());
    const double k = samples.curvature_per_mm[j];
    if (!std::isfinite(k)) continue;
    // A station without binormal is straight: it counts with curvature 0.
    const double sign = samples.binormal[j].dot(reference) >= 0.0 ? 1.0 : -1.0;
    sum += samples.binormal[j].isZero() ? 0.0 : sign * k;
    ++count;
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

}  // namespace

std::vector<Inflexion> FindInflexions(const DifferentialSamples& samples,
                                      const EvaluationOptions& options,
                                      const InflexionThresholds& thresholds) {
  std::vector<Inflexion> found;
  std::size_t last = samples.size();  // last station with a binormal
  for (std::size_t j = 0; j < samples.size(); ++j) {
    const double k = samples.curvature_per_mm[j];
    if (!std::isfinite(k) || k <= options.min_curvature_per_mm || samples.binormal[j].isZero()) {
      continue;
    }
    // Binormals at right angles (B_a . B_b ~ 0, e.g. where a path leaves one
    // plane for another) are a turn of the osculating plane, not a flip:
    // the sign of round-off must not decide it (a rigid motion would).
    if (last < samples.size() && samples.binormal[last].dot(samples.binormal[j]) < -kFlipDotTolerance) {
      Inflexion inf;
      inf.before = last;
      inf.after = j;
      const double s_mid = 0.5 * (samples.s_mm[last] + samples.s_mm[j]);
      inf.index = last;
      // Ties (within round-off) go to the earlier station, so that rigid
      // motions cannot move the report.
      const double tie_mm = 1e-9 * (samples.s_mm[j] - samples.s_mm[last]);
      for (std::size_t m = last + 1; m <= j; ++m) {
        if (std::abs(samples.s_mm[m] - s_mid) < std::abs(samples.s_mm[inf.index] - s_mid) - tie_mm) {
          inf.index = m;
        }
      }
      const Eigen::Vector3d& ref = samples.binormal[last];
      inf.mean_curvature_before_per_mm = MeanSignedCurvature(
          samples, ref, samples.s_mm[last] - thresholds.window_mm, samples.s_mm[last]);
      inf.mean_curvature_after_per_mm = MeanSignedCurvature(
          samples, ref, samples.s_mm[j], samples.s_mm[j] + thresholds.window_mm);
      const double c1 = inf.mean_curvature_before_per_mm, c2 = inf.mean_curvature_after_per_mm;
      inf.engineering = c1 * c2 < 0.0 && std::abs(c1) > thresholds.curvature_per_mm &&
                        std::abs(c2) > thresholds.curvature_per_mm;
      found.push_back(inf);
    }
    last = j;
  }
  return found;
}

}  // namespace tpfit
