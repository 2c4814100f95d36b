#pragma once
// Options of the tool-path quality evaluation (paper section 4). Every
// threshold is named here with its unit and default; the functions in
// evaluation/ take these structs and nothing hidden.

#include <string>

namespace tpfit {

struct EvaluationOptions {
  // Machining tolerance (mm). Used only to derive the inflexion neighbourhood
  // T_d and curvature threshold T_c when those are left at 0.
  double tolerance_mm = 0.01;

  // Point reduction before any finite difference (paper section 4): a G01
  // point closer than this to the last kept point is dropped (ReducePoints).
  // Must be > 0: coincident points have no finite difference.
  double merge_distance_mm = 1e-3;

  // C2 discontinuity rule (see c2_discontinuity.h): |F_i| > K * mean |F| of
  // the neighbours i-h..i+h excluding i, where K is this factor (paper: 3-5).
  double c2_factor = 3.0;
  // Half-width h of that neighbourhood in points (paper: i-4..i+4).
  int c2_half_window_points = 4;
  // |F| (1/mm^2) below which a point is never a C2 candidate, whatever the
  // mean: keeps round-off on exact circles and lines, and the tiny curvature
  // ripple of good splines, from firing the purely relative rule.
  double c2_min_dkds_per_mm2 = 1e-4;
  // The rule's candidate bar F_i > mean |F| is the run's own mean (the
  // paper). In a before/after comparison (tpfit fit) a smoother output has a
  // lower mean, and bumps the input's bar passes over count as breaks, also
  // on moves the output keeps unchanged. True: the output is judged against
  // the input run's bar (the same detector, the same bar, on both sides);
  // the count against its own is reported beside it. False: each side
  // against its own, the rule until 2026-12-24.
  bool c2_bar_from_input = true;

  // A point whose curvature is below this (1/mm) has no defined normal or
  // binormal: it never starts or ends a mathematical inflexion by itself.
  double min_curvature_per_mm = 1e-6;
  // Engineering inflexion neighbourhood T_d (mm, each side); 0 derives it as
  // max(20 * tolerance_mm, 0.01 * bounding-box diagonal).
  double inflexion_window_mm = 0.0;
  // Engineering inflexion curvature threshold T_c (1/mm); 0 derives it as
  // 8 * tolerance_mm / diagonal^2: the curvature of an arc as long as the
  // part's diagonal that leaves its chord by one tolerance.
  double inflexion_curvature_per_mm = 0.0;

  // A G01 vertex whose turning angle exceeds this (rad) is a shape corner.
  // Default 30 degrees.
  double corner_angle_rad = 0.5235987755982988;
  // dk/ds values with |dk/ds| below this (1/mm^2) count as zero when the
  // sign changes of dk/ds are counted (Kunzli 2010).
  double dkds_sign_epsilon_per_mm2 = 1e-6;

  // Stations (station_sampling.h): every path is evaluated by the paper's
  // finite differences on points at most this far apart along it (mm).
  // 0 derives it: for a G01 path the median segment length after point
  // reduction (the resolution the CAM system gave the path); for a spline
  // path evaluated alone, default_spline_spacing_mm. A before/after
  // comparison passes the input's spacing to the output (PathEvaluation
  // records the value used).
  double station_spacing_mm = 0.0;
  double default_spline_spacing_mm = 0.1;
  // Curves' stations also follow their curvature (station_sampling.h): a
  // step of about sqrt(8 eps / k) where that is shorter than h, the chord a
  // CAM system with chordal tolerance eps gives a bend of curvature k, so a
  // tight bend the G01 input resolved with short chords is seen as finely
  // on the curve that replaces it (mm, >= 0). 0 derives it: for a G01 path
  // its own CAM chordal tolerance (tolerance_estimate.h); a before/after
  // comparison passes the input's to the output; a spline path evaluated
  // alone has none (equal steps of h). Without it (curvature_stations
  // false) every curve gets equal steps of h, the rule until 2026-12-22.
  double station_chordal_tolerance_mm = 0.0;
  bool curvature_stations = true;
  // A polyline segment longer than this many spacings gets new points
  // (the paper: "for long-length line segment ... add new points").
  double long_segment_factor = 4.0;
  // Analytic column of splines: a curvature-vector jump at a knot or join
  // above this (1/mm) counts as a knot C2 break (num_knot_c2_breaks; the
  // curvature vector compared from both sides). Not a station feature.
  // 1e-4/mm: the jump from straight to a 10 m radius.
  double knot_curvature_jump_per_mm = 1e-4;

  // Worker threads for the per-run work (0: all cores). Runs are evaluated
  // independently and stored by index: results do not depend on it.
  int threads = 0;

  bool IsValid(std::string* why) const;
};

// The engineering-inflexion thresholds actually used for one path.
struct InflexionThresholds {
  double window_mm = 0.0;             // T_d
  double curvature_per_mm = 0.0;      // T_c
};

// Applies the documented rules above for the fields left at 0.
InflexionThresholds DeriveInflexionThresholds(const EvaluationOptions& options,
                                              double bounding_box_diagonal_mm);

}  // namespace tpfit
