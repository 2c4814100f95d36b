#pragma once
// The parametrisation choice shared by the OCC baselines, and its OCC enum.

#include <Approx_ParametrizationType.hxx>

#include <Eigen/Core>
#include <vector>

namespace tpfit {

// How OCC assigns initial parameters to the data points.
enum class OccParametrization {
  kChordLength,  // proportional to distances between points
  kCentripetal,  // proportional to square roots of those distances
  kUniform,      // evenly spaced (OCC Approx_IsoParametric)
};

inline Approx_ParametrizationType ToOccParametrization(OccParametrization p) {
  switch (p) {
    case OccParametrization::kChordLength:
      return Approx_ChordLength;
    case OccParametrization::kCentripetal:
      return Approx_Centripetal;
    case OccParametrization::kUniform:
      return Approx_IsoParametric;
  }
  return Approx_ChordLength;
}

// The parameters `parametrization` assigns to `points`, scaled to [u0, u1]
// (first point at u0, last at u1); evenly spaced if all points coincide.
// Used as foot-point hints where OCC does not expose its parameters.
std::vector<double> InitialParameters(const std::vector<Eigen::Vector3d>& points,
                                      OccParametrization parametrization, double u0, double u1);

}  // namespace tpfit
