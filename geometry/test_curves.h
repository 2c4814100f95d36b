#pragma once
// Analytic sample generators for tests and benchmarks of every module. Each
// returns points (mm) sampled at given arc-length spacing or count, with the
// analytic curvature (1/mm) and torsion (1/mm) at every point where they are
// known in closed form. Deterministic: the only randomness is the noise
// adder, seeded explicitly.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace tpfit {

struct AnalyticSamples {
  std::vector<Eigen::Vector3d> points;   // mm
  std::vector<double> curvature_per_mm;  // one per point
  std::vector<double> torsion_per_mm;    // one per point
  // The generator and its parameters, e.g. "circle_arc(radius_mm=5, ...)",
  // for the records of synthetic inputs.
  std::string generator;
};

// Number of points that samples a length at no more than spacing_mm apart
// (at least 2).
int PointCountForSpacing(double length_mm, double spacing_mm);

// Arc of a circle of radius_mm in the XY plane, centred at the origin, from
// angle 0 to angle_rad (either sign), `count` >= 2 points equally spaced in
// arc length. kappa = 1/R, tau = 0.
AnalyticSamples CircleArc(double radius_mm, double angle_rad, int count);

// Helix (r cos t, r sin t, c t), t in [0, angle_rad], equally spaced in arc
// length. kappa = r / (r^2 + c^2), tau = c / (r^2 + c^2).
AnalyticSamples Helix(double radius_mm, double rise_mm_per_rad, double angle_rad, int count);

// Segment from `from` to `to`, `count` >= 2 equally spaced points. kappa = tau = 0.
AnalyticSamples StraightLine(const Eigen::Vector3d& from, const Eigen::Vector3d& to, int count);

// Plane sine y = A sin(x) (mm), x in [0, x_length_mm], `count` points
// equally spaced in x. kappa = A |sin x| / (1 + A^2 cos^2 x)^{3/2}, tau = 0.
AnalyticSamples PlaneSine(double amplitude_mm, double x_length_mm, int count);

// Half ellipse (a cos t, b sin t, 0), t in [0, pi], cut into chords as a CAM
// system cuts a curve: each chord as long as it can be with its midpoint
// sagitta at most sagitta_mm (long chords on the flanks, short ones at the
// tips; parameter steps grown by 5 % from 1e-3 rad, the sagitta taken at
// the parameter midpoint). kappa = a b / (a^2 sin^2 t +
// b^2 cos^2 t)^{3/2}, tau = 0.
AnalyticSamples EllipseCamChords(double a_mm, double b_mm, double sagitta_mm);

// A designed curvature jump: a straight segment along +X of line_length_mm
// ending at the origin, continued tangentially (G1) by a counter-clockwise
// circle arc of radius_mm through arc_angle_rad. Curvature jumps 0 -> 1/R at
// the junction (the junction point itself reports 1/R). Spacing is at most
// spacing_mm along each piece; the junction is a sample point.
AnalyticSamples LineThenArc(double line_length_mm, double radius_mm, double arc_angle_rad,
                            double spacing_mm);

// The closed polygon through `vertices` (returning to the first), every
// vertex a sample, edges sampled at most spacing_mm apart. Curvature is 0 on
// the edges and reported as +infinity at the vertices (a corner); tau = 0.
AnalyticSamples Polygon(const std::vector<Eigen::Vector3d>& vertices, double spacing_mm);

// A closed rectangle of width_mm x height_mm in the XY plane, lower left
// corner at the origin, corners rounded by quarter circles of
// corner_radius_mm (< half of each side; CHECKed), starting at the middle of
// the bottom edge, counter-clockwise. kappa = 0 on edges, 1/r on arcs
// (tangency points report the arc's value).
AnalyticSamples RoundedRectangle(double width_mm, double height_mm, double corner_radius_mm,
                                 double spacing_mm);

// Adds independent Gaussian noise of standard deviation sigma_mm to every
// coordinate. Generator: std::mt19937_64 seeded with `seed`, drawn with
// std::normal_distribution<double>(0, sigma_mm) in point order, x then y
// then z (z too when planar_xy is false; with planar_xy true z is kept).
// The same seed reproduces the same noise.
std::vector<Eigen::Vector3d> AddGaussianNoise(const std::vector<Eigen::Vector3d>& points,
                                              double sigma_mm, std::uint64_t seed,
                                              bool planar_xy = false);

}  // namespace tpfit
