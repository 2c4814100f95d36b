// Exact solution of the point-smoothing problem (solvers/smoothing_problem.h).
//
// With the ends fixed, the m = n - 1 interior points Y (m x 3) enter f as
//   f = tr(Y^T H Y) - 2 tr(c^T Y) + const,  H = w_s T + w_p I,
// T = tridiag(-1, 2, -1) (the path Laplacian with Dirichlet ends) and
// c = w_p P_int + w_s (P_0 e_1^T + P_n e_m^T). Shifting Z = Y - 1 P_m^T,
//   f = tr(Z^T H Z) - 2 tr(b^T Z) + const,  b = c - H 1 P_m^T,
// and the constraint is |Z|_F^2 = r^2 = C - |P_0 - P_m|^2 - |P_n - P_m|^2
// (the interior part of the original spread, >= 0). The Lagrange conditions
// of f + lambda g are (H + lambda I) Z = b, |Z|_F^2 = r^2.
//
// Global minimum: a KKT point of a quadratic on a sphere is a global
// minimiser exactly when H + lambda I is positive semidefinite (the classical
// trust-region characterisation), i.e. lambda >= -alpha_min. T has the known
// eigenvectors q_k(j) = sqrt(2/(m+1)) sin(j k pi/(m+1)) and eigenvalues
// 2 - 2 cos(k pi/(m+1)), shared by H, so with beta = Q^T b (rows beta_k) the
// condition becomes the secular equation in sigma = lambda + alpha_min >= 0:
//   phi(sigma) = sum_k |beta_k|^2 / (delta_k + sigma)^2 = r^2,
// delta_k = alpha_k - alpha_min >= 0. phi decreases strictly on sigma > 0,
// so there is one root there: it is bracketed by (0, sqrt(S)/r] (S = sum
// |beta_k|^2) and found by Newton on psi = 1/sqrt(phi) - 1/r (nearly
// linear) safeguarded by bisection. Hard case (beta_min = 0 and
// phi(0+) <= r^2 over the other modes): sigma = 0 and the missing spread is
// added along the lowest mode q_min, in the direction of the original
// points' projection on it (x if that is 0); every such choice is a global
// minimiser.

#include <glog/logging.h>

#include <chrono>
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "solvers/smoothing_problem.h"

namespace tpfit {
namespace {

// Orthonormal eigenvectors of T (m x m), columns ordered by eigenvalue.
const Eigen::MatrixXd& LaplacianEigenvectors(int m) {
  thread_local std::vector<Eigen::MatrixXd> cache;
  if (static_cast<int>(cache.size()) <= m) cache.resize(m + 1);
  Eigen::MatrixXd& q = cache[m];
  if (q.rows() != m) {
    q.resize(m, m);
    const double scale = std::sqrt(2.0 / (m + 1));
    for (int j = 0; j < m; ++j) {
      for (int k = 0; k < m; ++k) q(j, k) = scale * std::sin((j + 1) * (k + 1) * M_PI / (m + 1));
    }
  }
  return q;
}

constexpr double kHardCaseRelative = 1e-24;  // |beta_min|^2 / S below this: treated as 0
constexpr double kRootRelative = 1e-15;      // |phi - r^2| / r^2 at convergence
constexpr int kMaxRootIterations = 200;

}  // namespace

SmoothingResult SmoothPointsExact(const SmoothingPoints& original,
                                  const SmoothingOptions& options) {
  std::string why;
  DCHECK(options.IsValid(&why)) << why;  // validated at the boundary
  const auto start = std::chrono::steady_clock::now();
  SmoothingResult result;
  result.points = original;
  SmoothingReport& rep = result.report;
  rep.usable = true;
  const int m = static_cast<int>(original.size()) - 2;
  const double ws = options.StretchWeight();
  const double wp = options.ShapeWeight();
  if (m >= 1) {
    const std::size_t n = original.size() - 1;
    const Eigen::Vector3d pm = Centroid(original);
    const double c_spread = SpreadAbout(original, pm);
    const double r2 = std::max(
        0.0, c_spread - (original[0] - pm).squaredNorm() - (original[n] - pm).squaredNorm());
    Eigen::MatrixXd b(m, 3);
    for (int j = 0; j < m; ++j) {
      const double row_sum = wp + ws * ((j == 0) + (j == m - 1));  // (H 1)_j
      b.row(j) = (wp * original[j + 1] - row_sum * pm).transpose();
    }
    b.row(0) += ws * original[0].transpose();
    b.row(m - 1) += ws * original[n].transpose();
    const Eigen::MatrixXd& q = LaplacianEigenvectors(m);
    const Eigen::MatrixXd beta = q.transpose() * b;
    Eigen::VectorXd alpha(m), delta(m), s(m);
    for (int k = 0; k < m; ++k) {
      const double tau = 2.0 - 2.0 * std::cos((k + 1) * M_PI / (m + 1));
      const double tau0 = 2.0 - 2.0 * std::cos(M_PI / (m + 1));
      alpha[k] = ws * tau + wp;
      delta[k] = ws * (tau - tau0);
      s[k] = beta.row(k).squaredNorm();
    }
    Eigen::MatrixXd zeta(m, 3);  // Q^T Z
    if (!options.constrain_spread) {
      for (int k = 0; k < m; ++k) zeta.row(k) = beta.row(k) / alpha[k];
      rep.multiplier = 0.0;
    } else if (r2 == 0.0) {
      zeta.setZero();
    } else {
      const double total = s.sum();
      // Modes sharing the lowest eigenvalue: all of them when w_s = 0.
      double s_min = 0.0, phi_rest = 0.0;
      for (int k = 0; k < m; ++k) {
        if (delta[k] == 0.0) s_min += s[k];
        else phi_rest += s[k] / (delta[k] * delta[k]);
      }
      double sigma = 0.0;
      if (s_min <= kHardCaseRelative * total && phi_rest <= r2) {
        for (int k = 0; k < m; ++k) {
          zeta.row(k) = delta[k] == 0.0 ? Eigen::RowVector3d::Zero()
                                        : Eigen::RowVector3d(beta.row(k) / delta[k]);
        }
        Eigen::RowVector3d dir = Eigen::RowVector3d::Zero();
        for (int j = 0; j < m; ++j) dir += q(j, 0) * (original[j + 1] - pm).transpose();
        if (dir.norm() == 0.0) dir = Eigen::RowVector3d::UnitX();
        zeta.row(0) += std::sqrt(r2 - phi_rest) * dir.normalized();
      } else {
        auto phi = [&](double sg, double* dphi) {
          double v = 0.0, d = 0.0;
          for (int k = 0; k < m; ++k) {
            const double den = delta[k] + sg;
            v += s[k] / (den * den);
            d -= 2.0 * s[k] / (den * den * den);
          }
          *dphi = d;
          return v;
        };
        const double r = std::sqrt(r2);
        double lo = 0.0, hi = std::sqrt(total) / r;
        sigma = hi;
        for (rep.iterations = 1; rep.iterations <= kMaxRootIterations; ++rep.iterations) {
          double dphi = 0.0;
          const double v = phi(sigma, &dphi);
          if (std::abs(v - r2) <= kRootRelative * r2) break;
          if (v > r2) lo = sigma; else hi = sigma;
          // Newton on psi = phi^{-1/2} - 1/r: psi' = -phi'/(2 phi^{3/2}).
          const double psi = 1.0 / std::sqrt(v) - 1.0 / r;
          const double dpsi = -0.5 * dphi / (v * std::sqrt(v));
          double next = sigma - psi / dpsi;
          if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
          if (next == sigma || hi - lo <= 1e-17 * hi) break;
          sigma = next;
        }
        rep.usable = rep.iterations <= kMaxRootIterations;
        for (int k = 0; k < m; ++k) zeta.row(k) = beta.row(k) / (delta[k] + sigma);
      }
      rep.multiplier = sigma - alpha.minCoeff();
    }
    const Eigen::MatrixXd z = q * zeta;
    for (int j = 0; j < m; ++j) result.points[j + 1] = z.row(j).transpose() + pm;
    if (options.constrain_spread) {
      rep.constraint_violation = RelativeSpreadViolation(result.points, original);
    }
  }
  rep.objective = SmoothingObjective(result.points, original, ws, wp);
  rep.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tpfit
