#pragma once
// CeresCurveFitter: the project's own subsection fitter. Chord-length
// parameters, a cubic knot vector (uniform, averaging, or adaptive
// refinement), the Ceres control-point fit of solvers/control_point_fit.h,
// and refinement until every data point is within the tolerance or a cap is
// hit. The deviation used inside is |C(u_i) - x_i| after Newton
// re-projection, an upper bound of the true distance (conservative). A cap
// hit is reported as usable = false with the reason; it is never accepted
// silently.

#include <string>

#include "solvers/control_point_fit.h"
#include "solvers/energy_weight_scaling.h"
#include "solvers/curve_fitter.h"

namespace tpfit {

enum class KnotStrategy {
  kUniform,    // clamped uniform knots; more control points (x growth) per round
  kAveraging,  // averaging of the data parameters; more control points per round
  kAdaptive,   // start with few spans, insert knots only where points are out of tolerance
};

enum class KnotInsertion {
  kSpanMidpoint,  // midpoint of every span holding an out-of-tolerance point
  kWorstPoint,    // the parameter of the worst point of every such span
};

struct CeresCurveFitterOptions {
  ControlPointFitOptions fit;  // weights, foot-point mode, linear solver, iterations
  KnotStrategy knot_strategy = KnotStrategy::kAdaptive;
  KnotInsertion insertion = KnotInsertion::kSpanMidpoint;  // kAdaptive only
  int initial_control_points = 4;  // count (>= 4) of the first round
  // When > 0, the first round has at least this many control points per
  // data point (long spans: a 4-point start is so far off that re-projected
  // parameters fold over and never recover).
  double initial_control_points_per_point = 0.0;
  // Each new knot vector starts from the previous round's re-projected
  // parameters (true) or from the chord-length parameters (false).
  bool warm_start_parameters = true;
  int max_control_points = 200;    // cap (count); exceeding it fails the fit
  int max_rounds = 40;             // cap on refinement rounds (count)
  double growth_factor = 1.5;      // kUniform/kAveraging: control points x this per round (> 1)
  // In kWorstPoint mode a worst point closer than this fraction of its span's
  // length to a span end falls back to the midpoint (keeps spans well shaped).
  double min_insertion_span_fraction = 0.1;
  // Read fit.{stretch,bend,torsion}_weight as dimensionless and scale them
  // by tolerance^2 / L^(2k) per request (solvers/energy_weight_scaling.h),
  // L the chord length of the request's points. Off: raw weights.
  bool scale_energy_weights = false;
  // How the dimensionless weights are scaled (solvers/energy_weight_scaling.h).
  EnergyWeightScaling weight_scaling = EnergyWeightScaling::kLengthPowers;
  // End the foot-point rounds of a knot vector as soon as every point is
  // within the request's tolerance (fit.target_residual_mm = tolerance): the
  // knot vector is accepted then whatever further rounds would do.
  bool stop_rounds_at_tolerance = true;
  // When > 0: the foot-point rounds of a fit on the caller's knots (knot
  // removal and re-placement try these), run without the stall stop of
  // fit.min_round_improvement. Such a fit is the verdict on a knot vector,
  // and parameters that have not converged reject vectors that would hold
  // the band. 0: the fit options as they are.
  int given_knots_foot_point_rounds = 0;
  // With fit.foot_point_mode = kTangentDistance: a request whose tolerance
  // is below this x its points' own chordal tolerance (the 95th percentile
  // of their vertex sagittas, geometry/chord_sagitta.h) is fitted with
  // kAlternating instead; 0: never. There the curve must hug the chords and
  // tangent refits only cost time and control points (README, method).
  double alternating_below_chordal_ratio = 0.0;
  // Whether a request that alternating_below_chordal_ratio turns to
  // kAlternating keeps its fairing energies. The fairing is there to hold
  // back curves that tangent refits let slide; on point-distance refits
  // that hug the chords it only costs knots (the 1,973-point butterfly at
  // 0.01 mm: 383 control points unfaired, 535 faired). false: drops them.
  bool fair_guarded_refits = false;

  bool IsValid(std::string* why) const;
};

class CeresCurveFitter : public CurveFitter {
 public:
  explicit CeresCurveFitter(const CeresCurveFitterOptions& options) : options_(options) {}
  std::string Name() const override { return "ceres"; }
  FitResult Fit(const FitRequest& request) const override;
  bool FitsOnGivenKnots() const override { return true; }

 private:
  const CeresCurveFitterOptions options_;
};

}  // namespace tpfit
