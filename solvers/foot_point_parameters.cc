#include "solvers/foot_point_parameters.h"

#include <algorithm>
#include <cmath>

namespace tpfit {

bool TryChordLengthParameters(const std::vector<Eigen::Vector3d>& points,
                              std::vector<double>* parameters) {
  parameters->clear();
  if (points.size() < 2) return false;
  std::vector<double> u(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    u[i] = u[i - 1] + (points[i] - points[i - 1]).norm();
  }
  const double total = u.back();
  if (!(total > 0.0) || !std::isfinite(total)) return false;
  for (double& v : u) v /= total;
  u.back() = 1.0;
  *parameters = std::move(u);
  return true;
}

bool NewtonProjectionOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* w) {
    if (why != nullptr) *why = w;
    return false;
  };
  if (max_iterations < 0) return fail("max_iterations < 0");
  if (!(parameter_tolerance > 0.0)) return fail("parameter_tolerance must be > 0");
  if (max_step_halvings < 0) return fail("max_step_halvings < 0");
  return true;
}

void ReprojectParameters(const BSplineCurve& curve, const std::vector<Eigen::Vector3d>& points,
                         const NewtonProjectionOptions& options, std::vector<double>* parameters,
                         std::vector<double>* distances_mm) {
  const double lo = curve.StartParameter();
  const double hi = curve.EndParameter();
  if (distances_mm != nullptr) distances_mm->resize(points.size());
  Eigen::Vector3d d[3];
  for (std::size_t i = 0; i < points.size(); ++i) {
    double u = std::clamp((*parameters)[i], lo, hi);
    curve.EvaluateDerivatives(u, 2, d);
    double dist2 = (d[0] - points[i]).squaredNorm();
    for (int it = 0; it < options.max_iterations; ++it) {
      const Eigen::Vector3d e = d[0] - points[i];
      const double f = e.dot(d[1]);
      const double gauss_newton = d[1].squaredNorm();
      double fprime = gauss_newton + e.dot(d[2]);
      if (!(fprime > 0.0)) fprime = gauss_newton;
      if (!(fprime > 0.0)) break;  // zero speed: no descent direction from here
      double step = -f / fprime;
      bool improved = false;
      for (int halving = 0; halving <= options.max_step_halvings; ++halving) {
        const double trial = std::clamp(u + step, lo, hi);
        Eigen::Vector3d td[3];
        curve.EvaluateDerivatives(trial, 2, td);
        const double trial_dist2 = (td[0] - points[i]).squaredNorm();
        if (trial_dist2 <= dist2) {
          step = trial - u;
          u = trial;
          dist2 = trial_dist2;
          d[0] = td[0];
          d[1] = td[1];
          d[2] = td[2];
          improved = true;
          break;
        }
        step *= 0.5;
      }
      if (!improved || std::abs(step) < options.parameter_tolerance) break;
    }
    (*parameters)[i] = u;
    if (distances_mm != nullptr) (*distances_mm)[i] = std::sqrt(dist2);
  }
}

}  // namespace tpfit
