#pragma once
// Foot-point parameters u_i of data points on a curve: the chord-length start
// values and the Newton re-projection used by the alternating fit (fit with u
// fixed, re-project, repeat). The re-projection is local (it starts from the
// current u_i), so |C(u_i) - x_i| afterwards is an upper bound of the true
// point-to-curve distance: conservative for a tolerance check inside a
// fitter. The independent distance lives in geometry/, not here.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/bspline_curve.h"

namespace tpfit {

// Cumulative chord length normalised to [0, 1]: u_0 = 0, u_{n-1} = 1.
// Returns false (and leaves *parameters empty) when there are fewer than two
// points or all points coincide (zero total chord length).
bool TryChordLengthParameters(const std::vector<Eigen::Vector3d>& points,
                              std::vector<double>* parameters);

struct NewtonProjectionOptions {
  int max_iterations = 10;                // Newton steps per point
  double parameter_tolerance = 1e-13;     // stop when |du| falls below (unit of u)
  int max_step_halvings = 6;              // backtracking when a step increases the distance

  bool IsValid(std::string* why) const;
};

// For each i, moves parameters[i] to a local minimiser of |C(u) - x_i| within
// the curve's parameter range by safeguarded Newton on f(u) = (C - x).C'
// (falls back to the Gauss-Newton denominator |C'|^2 where f' <= 0, and halves
// steps that increase the distance). Never increases any distance. Writes
// |C(u_i) - x_i| in mm to *distances_mm when it is not null.
void ReprojectParameters(const BSplineCurve& curve, const std::vector<Eigen::Vector3d>& points,
                         const NewtonProjectionOptions& options, std::vector<double>* parameters,
                         std::vector<double>* distances_mm);

}  // namespace tpfit
