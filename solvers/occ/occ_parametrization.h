#pragma once
// The parametrisation choice shared by the OCC baselines, and its OCC enum.

#include <Approx_ParametrizationType.hxx>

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

}  // namespace tpfit
