#pragma once
// Three-point-arc tangents for HBP refinement (paper section 2.2, step 2.2b,
// after Yau and Wang 2007): the tangent at P_i of the circle through
// (P_{i-2}, P_{i-1}, P_i) and of the circle through (P_i, P_{i+1}, P_{i+2}).
//
// Tangent at an end point C of the circle through A, B, C: inverting about C
// maps the circle to the line through a/|a|^2 and b/|b|^2 (a = A - C,
// b = B - C), and the tangent at C is parallel to that line:
//   t ~ a/|a|^2 - b/|b|^2.
// For a collinear triple (|a x b| <= collinear_sine |a||b|) the tangent is
// the chord direction instead, by definition.

#include <Eigen/Core>

namespace tpfit {

// Unit tangent at p_i of the circle through p_im2, p_im1, p_i, oriented along
// the travel direction (towards p_i from p_im1). Points must be distinct.
Eigen::Vector3d IncomingArcTangent(const Eigen::Vector3d& p_im2, const Eigen::Vector3d& p_im1,
                                   const Eigen::Vector3d& p_i, double collinear_sine);

// Unit tangent at p_i of the circle through p_i, p_ip1, p_ip2, oriented along
// the travel direction (from p_i towards p_ip1).
Eigen::Vector3d OutgoingArcTangent(const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_ip1,
                                   const Eigen::Vector3d& p_ip2, double collinear_sine);

// Unit tangent at the middle point b of the circle through a, b, c (by the
// same inversion: t ~ (c-b)/|c-b|^2 - (a-b)/|a-b|^2, the chord direction for
// a collinear triple), oriented from a towards c. Used at the second and
// next-to-last points of a run, where one of the two arcs does not exist.
Eigen::Vector3d MiddleArcTangent(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Eigen::Vector3d& c);

// Angle between two vectors in [0, pi] (rad), atan2-based so that it stays
// accurate near 0 and pi. Zero vectors give 0.
double AngleBetween(const Eigen::Vector3d& u, const Eigen::Vector3d& v);

}  // namespace tpfit
