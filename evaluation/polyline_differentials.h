#pragma once
// Finite-difference differential properties of a G01 polyline, as paper
// section 4 defines them, on points that the caller has already reduced
// (ReducePoints: no two consecutive points coincide).
//
// With chord length s_i and first divided differences
//   T[s_i, s_{i-1}] = (P_i - P_{i-1}) / (s_i - s_{i-1}),
// higher divided differences are formed recursively as in the paper. A divided
// difference of order n approximates C^(n)(s) / n!, so (project decision, the
// paper prints the bare divided difference, which would give a circle the
// curvature 1/(2R)) the derivative estimates are scaled by n!:
//   C''_i  = 2 T[s_{i+1}, s_i, s_{i-1}],           k_i = |C''_i|
//   C'''   = 6 T[s_{i+2}, s_{i+1}, s_i, s_{i-1}] (and the one shifted back),
//   J_i    = 1/2 |C'''(i-2..i+1) + C'''(i-1..i+2)|   (the paper's average)
//   F_i    = 1/2 ((k_{i+1}-k_i)/(s_{i+1}-s_i) + (k_i-k_{i-1})/(s_i-s_{i-1}))
// Torsion (READING_NOTES point 9): T_i = unit(P_{i+1} - P_{i-1}),
// N_i = unit(C''_i), B_i = unit(T_i x N_i), and
//   tau_i = -N_i . 1/2 ((B_i-B_{i-1})/(s_i-s_{i-1}) + (B_{i+1}-B_i)/(s_{i+1}-s_i)).
// Stencils: k needs i-1..i+1, J, F and tau need i-2..i+2; values the stencil
// cannot reach are NaN. Torsion is NaN where any of the three curvatures is
// below min_curvature_per_mm (the binormal is not defined there).

#include "evaluation/differential_samples.h"
#include "geometry/polyline.h"

namespace tpfit {

DifferentialSamples ComputePolylineDifferentials(const Polyline& points,
                                                 double min_curvature_per_mm);

}  // namespace tpfit
