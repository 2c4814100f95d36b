#include "tests/occ/occ_fit_support.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace tpfit {
namespace occ_test {

std::vector<Eigen::Vector3d> SampleArc(double radius_mm, double sweep_rad, int count) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < count; ++i) {
    const double a = sweep_rad * i / (count - 1);
    out.emplace_back(radius_mm * std::cos(a), radius_mm * std::sin(a), 0.0);
  }
  return out;
}

std::vector<Eigen::Vector3d> SampleNoisyArc(double radius_mm, double sweep_rad, int count,
                                            double noise_mm, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-noise_mm, noise_mm);
  std::vector<Eigen::Vector3d> out = SampleArc(radius_mm, sweep_rad, count);
  for (Eigen::Vector3d& p : out) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  return out;
}

std::vector<Eigen::Vector3d> SampleWavyCurve(int count) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < count; ++i) {
    const double x = 30.0 * i / (count - 1);
    out.emplace_back(x, 2.0 * std::sin(x), 0.5 * std::cos(0.7 * x));
  }
  return out;
}

BSplineCurve ReferenceCubic() {
  BSplineCurve c;
  c.degree = 3;
  c.knots = {0, 0, 0, 0, 0.2, 0.45, 0.7, 1, 1, 1, 1};
  c.control_points = {{0, 0, 0},  {3, 4, 1},  {7, 5, 2},  {10, 1, 2},
                      {13, -2, 1}, {17, 0, 0}, {20, 3, 1}};
  return c;
}

std::vector<Eigen::Vector3d> SampleCurve(const BSplineCurve& curve, int count) {
  std::vector<Eigen::Vector3d> out;
  const double u0 = curve.StartParameter();
  const double u1 = curve.EndParameter();
  for (int i = 0; i < count; ++i) out.push_back(curve.Evaluate(u0 + (u1 - u0) * i / (count - 1)));
  return out;
}

double IndependentMaxDistanceMm(const BSplineCurve& curve,
                                const std::vector<Eigen::Vector3d>& points) {
  const std::vector<Eigen::Vector3d> samples = SampleCurve(curve, kDistanceSamples);
  double worst = 0.0;
  for (const Eigen::Vector3d& p : points) {
    double best = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& s : samples) best = std::min(best, (s - p).squaredNorm());
    worst = std::max(worst, std::sqrt(best));
  }
  return worst;
}

}  // namespace occ_test
}  // namespace tpfit
