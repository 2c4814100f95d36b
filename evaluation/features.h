#pragma once
// Feature points of a sampled path (paper section 4): shape corners, C2
// discontinuities, mathematical and engineering inflexions. Pure functions
// of DifferentialSamples and named thresholds.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "evaluation/differential_samples.h"
#include "evaluation/evaluation_options.h"

namespace tpfit {

// Bits of the per-station feature mask (points.csv column `flags`).
enum FeatureFlag : std::uint8_t {
  kFeatureCorner = 1,
  kFeatureC2Discontinuity = 2,
  kFeatureInflexionMath = 4,
  kFeatureInflexionEngineering = 8,
  kFeatureHardBreak = 16,  // a corner passed in by the caller (the pipeline's HBPs)
};

// Shape corners by turning angle: station i (interior) whose chords
// P_i - P_{i-1} and P_{i+1} - P_i make an angle above corner_angle_rad.
std::vector<std::size_t> FindCornersByTurningAngle(const std::vector<Eigen::Vector3d>& points_mm,
                                                   double corner_angle_rad);

// C2 discontinuities, rule "neighbour mean" (project reading of the paper):
// with F = |dk/ds| (a drop of curvature is as much a break as a rise),
//   candidate:  F_i > mean of all defined F  and  F_i > c2_min_dkds_per_mm2;
//   confirmed:  F_i > K * (mean of F_j, j in i-h..i+h, j != i, defined) and
//               F_i is the largest F in that window (one point per break).
// The paper prints the local sum over i-4..i+4 *including* F_i; for K >= 1
// and F >= 0 that can never be exceeded, so its neighbourhood is read as the
// 8 points around P_i ("we take 8 data points around P_i") and as a mean.
std::vector<std::size_t> FindC2Discontinuities(const std::vector<double>& dkds_per_mm2,
                                               const EvaluationOptions& options);

// The rule's candidate bar on its own path: the mean |F| of the defined
// values (0 when none is).
double C2CandidateBar(const std::vector<double>& dkds_per_mm2);

// The same rule with the candidate bar given instead of the path's own
// mean. A before/after comparison judges both paths against one bar (the
// input's): with its own, a path made smoother has a lower bar, and a bump
// that the same bar would pass over counts as a break.
std::vector<std::size_t> FindC2DiscontinuitiesAbove(const std::vector<double>& dkds_per_mm2,
                                                    const EvaluationOptions& options,
                                                    double candidate_bar_per_mm2);

// Mathematical inflexions in 3-D: the binormal flips, B_a . B_b < 0, between
// consecutive stations a < b that have a binormal (k > min_curvature_per_mm);
// stations without one in between are skipped. For a plane curve this is the
// sign change of the signed curvature. The inflexion is reported at the
// station of a..b whose arc length is closest to (s_a + s_b) / 2 (ties: the
// earlier); two inflexions may share a reported station, so counts are taken
// from the list, not from the flags.
struct Inflexion {
  std::size_t index = 0;    // reported station
  std::size_t before = 0;   // a
  std::size_t after = 0;    // b
  bool engineering = false;
  double mean_curvature_before_per_mm = 0.0;  // C_m1 (signed, + along B_a)
  double mean_curvature_after_per_mm = 0.0;   // C_m2
};

// Finds the mathematical inflexions and classifies each: with the signed
// curvature k_j * sign(B_j . B_a), C_m1 is its mean over the stations with
// s in [s_a - T_d, s_a], C_m2 over s in [s_b, s_b + T_d]; the inflexion is an
// engineering one when C_m1 * C_m2 < 0 and |C_m1|, |C_m2| > T_c.
std::vector<Inflexion> FindInflexions(const DifferentialSamples& samples,
                                      const EvaluationOptions& options,
                                      const InflexionThresholds& thresholds);

}  // namespace tpfit
