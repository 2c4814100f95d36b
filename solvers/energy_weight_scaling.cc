#include "solvers/energy_weight_scaling.h"

namespace tpfit {

const char* EnergyWeightScalingName(EnergyWeightScaling s) {
  switch (s) {
    case EnergyWeightScaling::kLengthPowers:
      return "length_powers";
    case EnergyWeightScaling::kSimilarity:
      return "similarity";
    case EnergyWeightScaling::kPerPoint:
      return "per_point";
  }
  return "?";
}

ControlPointFitOptions WithScaledEnergyWeights(const ControlPointFitOptions& options,
                                               double tolerance_mm, double length_mm,
                                               EnergyWeightScaling scaling,
                                               std::size_t num_points) {
  ControlPointFitOptions scaled = options;
  if (!(length_mm > 0.0)) return scaled;
  const double t2 = tolerance_mm * tolerance_mm;
  const double l2 = length_mm * length_mm;
  if (scaling == EnergyWeightScaling::kSimilarity) {
    scaled.stretch_weight = options.stretch_weight * t2 / l2;
    scaled.bend_weight = options.bend_weight * t2 / l2;
    scaled.torsion_weight = options.torsion_weight * t2 / l2;
    return scaled;
  }
  if (scaling == EnergyWeightScaling::kPerPoint) {
    // (h / L)^2 = 1 / (N - 1)^2; two points or fewer have no interior to fair.
    const double n1 = num_points > 1 ? static_cast<double>(num_points - 1) : 1.0;
    const double r2 = 1.0 / (n1 * n1);
    scaled.stretch_weight = options.stretch_weight * t2 / l2;
    scaled.bend_weight = options.bend_weight * t2 / l2 * r2;
    scaled.torsion_weight = options.torsion_weight * t2 / l2 * r2 * r2;
    return scaled;
  }
  scaled.stretch_weight = options.stretch_weight * t2 / l2;
  scaled.bend_weight = options.bend_weight * t2 / (l2 * l2);
  scaled.torsion_weight = options.torsion_weight * t2 / (l2 * l2 * l2);
  return scaled;
}

}  // namespace tpfit
