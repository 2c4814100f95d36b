#include "pipeline/hbp_three_point_arc.h"

#include <Eigen/Geometry>
#include <cmath>

namespace tpfit {
namespace {

// Tangent at C of the circle through A, B, C, as an unnormalised direction
// that points from the C side towards the chord C->B ("away" from C along
// the arc); callers orient it.
Eigen::Vector3d EndTangent(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           double collinear_sine) {
  const double na2 = a.squaredNorm();
  const double nb2 = b.squaredNorm();
  const double cross = a.cross(b).norm();
  if (cross <= collinear_sine * std::sqrt(na2 * nb2)) {
    return b;  // collinear: the chord direction from C to its neighbour B
  }
  return a / na2 - b / nb2;
}

}  // namespace

Eigen::Vector3d IncomingArcTangent(const Eigen::Vector3d& p_im2, const Eigen::Vector3d& p_im1,
                                   const Eigen::Vector3d& p_i, double collinear_sine) {
  // C = p_i, neighbour B = p_im1, far point A = p_im2.
  Eigen::Vector3d t = EndTangent(p_im2 - p_i, p_im1 - p_i, collinear_sine);
  const Eigen::Vector3d travel = p_i - p_im1;
  if (t.dot(travel) < 0.0) t = -t;
  const double n = t.norm();
  return n > 0.0 ? Eigen::Vector3d(t / n) : Eigen::Vector3d(travel.normalized());
}

Eigen::Vector3d OutgoingArcTangent(const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_ip1,
                                   const Eigen::Vector3d& p_ip2, double collinear_sine) {
  Eigen::Vector3d t = EndTangent(p_ip2 - p_i, p_ip1 - p_i, collinear_sine);
  const Eigen::Vector3d travel = p_ip1 - p_i;
  if (t.dot(travel) < 0.0) t = -t;
  const double n = t.norm();
  return n > 0.0 ? Eigen::Vector3d(t / n) : Eigen::Vector3d(travel.normalized());
}

Eigen::Vector3d MiddleArcTangent(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = b - a, v = c - b;
  Eigen::Vector3d t = v / v.squaredNorm() + u / u.squaredNorm();
  if (t.dot(c - a) < 0.0) t = -t;
  const double n = t.norm();
  return n > 0.0 ? Eigen::Vector3d(t / n) : Eigen::Vector3d((c - a).normalized());
}

double AngleBetween(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace tpfit
