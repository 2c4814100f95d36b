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
// weight means the same on a short piece and on a whole long span... as
// long as both have the same number of points. The data term is the MEAN
// squared residual (ControlPointFitOptions: weight 1/N per point), while the
// energy integrates over the whole piece: on a span of N points spaced h
// (L = N h) the similarity factor makes the local trade-off between a
// point's residual and the curvature there grow like N^2, so a weight that
// barely fairs a 20-point subsection flattens a 2,000-point span off its
// band (measured: tpfit fit of the butterfly at 0.01 mm, span method, any
// bend weight above 1e-8 fails every long span).
//
// kPerPoint keeps the trade-off local: the cost is
//   (1/N) [ sum_i r_i^2 + w tol^2 sum_points (h^(k-1) |d^k C/ds^k|)^2 ],
// a residual of one tolerance at a point against a dimensionless k-th
// derivative of one at the same point, which with u ~ s / L gives
//   raw = w * tolerance^2 * h^(2k-2) / L^(2k),   h = L / (N - 1).
// Still similarity invariant (h / L is dimensionless), and the same weight
// fairs a span of 20 and one of 2,000 points alike.

#include <cstddef>

#include "solvers/control_point_fit.h"

namespace tpfit {

enum class EnergyWeightScaling {
  kLengthPowers,  // raw = w tol^2 / L^(2k): the paper method as first built
  kSimilarity,    // raw = w tol^2 / L^2 for k = 1, 2, 3: similarity invariant
  kPerPoint,      // raw = w tol^2 h^(2k-2) / L^(2k): similarity and length invariant
};
const char* EnergyWeightScalingName(EnergyWeightScaling s);

// `options` with its three energy weights read as dimensionless and
// converted to raw weights for `num_points` data points of chord length
// `length_mm` (> 0; num_points matters to kPerPoint only).
ControlPointFitOptions WithScaledEnergyWeights(
    const ControlPointFitOptions& options, double tolerance_mm, double length_mm,
    EnergyWeightScaling scaling = EnergyWeightScaling::kLengthPowers, std::size_t num_points = 0);

}  // namespace tpfit
