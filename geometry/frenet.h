#pragma once
// Frenet quantities of a curve from its first three parameter derivatives
// d1 = C', d2 = C'', d3 = C''' (any parametrisation, not necessarily by arc
// length). Templated on the scalar T (double or ceres::Jet): only
// arithmetic, cross/dot products and sqrt are used, and every sqrt or
// division that can meet 0 is guarded as documented per function.
//
// Units: with C in mm, curvature is 1/mm, torsion 1/mm, dkappa/ds 1/mm^2.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace tpfit {

template <typename T>
using Vector3T = Eigen::Matrix<T, 3, 1>;

// Below this curvature (1/mm: a radius of 1e9 mm) a curve counts as straight
// for torsion and dkappa/ds, whose formulas divide by |C' x C''|.
constexpr double kStraightCurvaturePerMm = 1e-9;
// |C' x C''| below this fraction of |C'| |C''| is treated as round-off of a
// zero cross product (C'' parallel to C').
constexpr double kParallelCrossFraction = 1e-12;

// C' / |C'|; the zero vector when C' = 0 (a cusp has no tangent).
template <typename T>
Vector3T<T> UnitTangent(const Vector3T<T>& d1) {
  using std::sqrt;
  const T speed_sq = d1.squaredNorm();
  if (!(speed_sq > T(0.0))) return Vector3T<T>::Zero();
  return d1 / sqrt(speed_sq);
}

// kappa N = (C' x C'') x C' / |C'|^4. No sqrt, so smooth for Jets even on
// straight pieces; the zero vector when C' = 0.
template <typename T>
Vector3T<T> CurvatureVector(const Vector3T<T>& d1, const Vector3T<T>& d2) {
  const T speed_sq = d1.squaredNorm();
  if (!(speed_sq > T(0.0))) return Vector3T<T>::Zero();
  return d1.cross(d2).cross(d1) / (speed_sq * speed_sq);
}

// kappa^2 = |C' x C''|^2 / |C'|^6: sqrt-free, use it inside cost functions.
template <typename T>
T CurvatureSquared(const Vector3T<T>& d1, const Vector3T<T>& d2) {
  const T speed_sq = d1.squaredNorm();
  if (!(speed_sq > T(0.0))) return T(0.0);
  return d1.cross(d2).squaredNorm() / (speed_sq * speed_sq * speed_sq);
}

// kappa = |C' x C''| / |C'|^3 (0 when C' = 0). Its derivative is undefined
// where kappa = 0 (sqrt at 0): prefer CurvatureSquared for Jets.
template <typename T>
T Curvature(const Vector3T<T>& d1, const Vector3T<T>& d2) {
  using std::sqrt;
  const T k2 = CurvatureSquared(d1, d2);
  return k2 > T(0.0) ? sqrt(k2) : T(0.0);
}

namespace frenet_internal {
// True when C' x C'' is too small for torsion or dkappa/ds: curvature below
// kStraightCurvaturePerMm, or the cross product within round-off of zero.
template <typename T>
bool NearlyStraight(const Vector3T<T>& d1, const Vector3T<T>& d2) {
  const T speed_sq = d1.squaredNorm();
  const T cross_sq = d1.cross(d2).squaredNorm();
  const T straight =
      T(kStraightCurvaturePerMm * kStraightCurvaturePerMm) * speed_sq * speed_sq * speed_sq;
  const T round_off =
      T(kParallelCrossFraction * kParallelCrossFraction) * speed_sq * d2.squaredNorm();
  return !(speed_sq > T(0.0)) || !(cross_sq > straight) || !(cross_sq > round_off);
}
}  // namespace frenet_internal

// tau = (C' x C'') . C''' / |C' x C''|^2; 0 where the curve is nearly
// straight (see frenet_internal::NearlyStraight): there the osculating plane,
// and so torsion, is undefined.
template <typename T>
T Torsion(const Vector3T<T>& d1, const Vector3T<T>& d2, const Vector3T<T>& d3) {
  if (frenet_internal::NearlyStraight(d1, d2)) return T(0.0);
  const Vector3T<T> b = d1.cross(d2);
  return b.dot(d3) / b.squaredNorm();
}

// d kappa / ds with a = C', b = C'', c = C''' and w = a x b:
//   dkappa/ds = (w . (a x c)) / (|w| |a|^4) - 3 |w| (a . b) / |a|^6.
// 0 where the curve is nearly straight (kappa's derivative does not exist
// where kappa = 0 changes sign, e.g. at an inflection).
template <typename T>
T CurvatureDerivativeWrtArcLength(const Vector3T<T>& d1, const Vector3T<T>& d2,
                                  const Vector3T<T>& d3) {
  using std::sqrt;
  if (frenet_internal::NearlyStraight(d1, d2)) return T(0.0);
  const Vector3T<T> w = d1.cross(d2);
  const T w_norm = sqrt(w.squaredNorm());
  const T speed_sq = d1.squaredNorm();
  return w.dot(d1.cross(d3)) / (w_norm * speed_sq * speed_sq) -
         T(3.0) * w_norm * d1.dot(d2) / (speed_sq * speed_sq * speed_sq);
}

}  // namespace tpfit
