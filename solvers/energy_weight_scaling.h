#pragma once
// Scale-free energy weights. The energies of ControlPointFitOptions are raw
// integrals over u in [0, 1]: for a piece of chord length L at constant
// speed, integral |C^(k)|^2 du is L^(2k) times a dimensionless shape factor
// (stretch: 1; bend: L * integral kappa^2 ds; ...). Against a data term
// measured in mm^2, a raw weight therefore means different things on a 1 mm
// and on a 50 mm subsection. A dimensionless weight w is turned into
//   raw = w * tolerance^2 / L^(2k),   k = 1 stretch, 2 bend, 3 torsion proxy,
// so that w = 1 makes the energy of a "unit-shaped" piece cost as much as a
// deviation of one tolerance. That is the paper method's scaling
// (kLengthPowers), kept so that its results reproduce.
//
// It is right only for stretch. C(u) is linear in the control points and u
// stays in [0, 1], so under a similarity x -> lambda x every integral
// |C^(k)|^2 du scales by lambda^2, whatever k: the scale-free factor is
// tolerance^2 / L^2 for every order (kSimilarity). With it, points and
// tolerance scaled by lambda give the same fit scaled by lambda, and a
// weight means the same on a short piece and on a whole long span.

#include "solvers/control_point_fit.h"

namespace tpfit {

enum class EnergyWeightScaling {
  kLengthPowers,  // raw = w tol^2 / L^(2k): the paper method as first built
  kSimilarity,    // raw = w tol^2 / L^2 for k = 1, 2, 3: similarity invariant
};
const char* EnergyWeightScalingName(EnergyWeightScaling s);

// `options` with its three energy weights read as dimensionless and
// converted to raw weights for data of chord length `length_mm` (> 0).
ControlPointFitOptions WithScaledEnergyWeights(
    const ControlPointFitOptions& options, double tolerance_mm, double length_mm,
    EnergyWeightScaling scaling = EnergyWeightScaling::kLengthPowers);

}  // namespace tpfit
