#pragma once
// The two-sided tolerance band inside the fit (README "tolerance band"):
// a fitted piece is accepted only when (a) every input point is within the
// tolerance of it and (b) the whole piece is within the tolerance of the
// input polyline it replaces. A cubic can pass through every point and still
// bulge between two of them where the CAM system wrote a long move (sparse
// data); the paper's C2 rule hints at the cure, "add new points on long
// segments": data samples are placed along long segments before the fit,
// and where the fit still leaves the band, on the segments it leaves from,
// before the fit is repeated (the adaptive fitter then inserts knots there;
// every span keeps data, so the Schoenberg-Whitney condition holds).

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "geometry/bspline_curve.h"
#include "geometry/curve_polyline_bound.h"
#include "solvers/curve_fitter.h"

namespace tpfit {

struct BandOptions {
  // Segments longer than this multiple of the median segment length of a
  // subsection get evenly spaced data samples at about the median spacing
  // before the first fit (dimensionless; 0 adds none).
  double long_segment_factor = 2.0;
  // Re-fits with more samples on the segments a fit leaves the band from
  // (count; each doubles those segments' samples).
  int max_refinements = 4;
  // Most samples on one input segment (count).
  int max_samples_per_segment = 64;
  bool IsValid(std::string* why) const;
};

struct BandDeviation {
  double points_mm = 0.0;  // (a) max distance of the points to the curve (exact)
  double path_mm = 0.0;    // (b) upper bound of the curve's distance to the polyline
  // Curve parameter intervals possibly outside the band (direction b).
  std::vector<std::pair<double, double>> outside;
  bool Within(double tolerance_mm) const {
    return points_mm <= tolerance_mm && path_mm <= tolerance_mm;
  }
};

// Both directions of `curve` against the polyline through `points`. The (b)
// bound is refined only as far as deciding against `tolerance_mm` needs.
BandDeviation MeasureBand(const BSplineCurve& curve, const PolylineDistanceField& polyline,
                          double tolerance_mm);

// Data samples on a polyline: its points plus evenly spaced samples on the
// segments that need them, refined where a fit leaves the band.
class SegmentSampling {
 public:
  // `points` must outlive this object.
  SegmentSampling(const std::vector<Eigen::Vector3d>& points, const BandOptions& options);
  std::vector<Eigen::Vector3d> Samples() const;
  std::size_t NumAdded() const;
  // Doubles the samples of every segment nearest to the curve on the
  // `outside` intervals. False when no segment could take more.
  bool RefineWhere(const BSplineCurve& curve,
                   const std::vector<std::pair<double, double>>& outside,
                   const PolylineDistanceField& field);

 private:
  const std::vector<Eigen::Vector3d>& points_;
  std::vector<int> pieces_;  // per segment: samples + 1
  int max_pieces_ = 1;
};

// One C2 fit of the polyline through `points` inside the band: samples on
// long segments, then re-fits with more samples where the curve leaves the
// band, up to options.max_refinements. The control-point cap is one less
// than the points plus half the added samples (they stand for curve the
// points alone did not describe).
struct BandFitOutcome {
  bool accepted = false;
  BSplineCurve curve;   // the last fit: the accepted one when accepted
  std::vector<double> parameters;  // the fitter's final u_i of request.points, if it has them
  BandDeviation band;   // of the last curve measured
  bool fit_failed = false;    // the fitter gave no usable spline
  bool points_off = false;    // rejected by direction (a)
  bool path_off = false;      // rejected by direction (b)
  std::string fitter_message;  // when fit_failed
  int refinements = 0;
  FitRequest request;  // the last one made (its points include the samples)
};
BandFitOutcome FitInsideBand(const CurveFitter& fitter, const std::vector<Eigen::Vector3d>& points,
                             const PolylineDistanceField& field, double tolerance_mm,
                             const BandOptions& options,
                             const std::optional<Eigen::Vector3d>& start_tangent,
                             const std::optional<Eigen::Vector3d>& end_tangent);

// How a knot re-fit of removal and re-placement may still get inside.
struct KnotRefitOptions {
  // Lawson re-weightings towards the minimax fit of a re-fit that misses the
  // band by less than half the tolerance again (count, 0 = least squares).
  int minimax_rounds = 2;
  // Re-fits with the polyline sampled more where the points are inside but
  // the curve between them is not (count, 0 = none).
  int path_samplings = 2;
};

// Knot removal where the band allows: the adaptive fit inserts knots until
// every point is within the tolerance, one per offending span a round, and
// so ends with more than the band needs. Batches of the interior knots whose
// removal changes the curve least (smallest jump of the third derivative
// times the local knot spacing cubed, no two neighbours in one batch) are
// removed and the piece re-fitted on the remaining knots; a batch is kept
// when the re-fit is inside the band both ways and `acceptable`, and halved
// otherwise, for at most `max_trials` re-fits; a re-fit that misses by less
// than half the tolerance again is re-weighted towards the minimax fit
// (Lawson), and one whose curve leaves the band between inside points is
// sampled more there, as `refit` allows. `fitter` must fit on given
// knots (CurveFitter::FitsOnGivenKnots); `request` is the accepted fit's and
// `parameters` its final u_i of request.points: each re-fit starts from
// them (the points' nearest feet would jump between the branches of a
// curve that crosses itself; empty: the feet, while they stay in order).
struct KnotRemovalOutcome {
  BSplineCurve curve;  // the accepted curve, with the knots that could go removed
  std::vector<double> parameters;  // its u_i
  int removed = 0;     // interior knots removed
  int trials = 0;      // re-fits made
};
KnotRemovalOutcome RemoveKnotsInsideBand(const CurveFitter& fitter, const FitRequest& request,
                                         const BSplineCurve& accepted,
                                         const std::vector<double>& parameters,
                                         const PolylineDistanceField& field, double tolerance_mm,
                                         int max_trials, const KnotRefitOptions& refit,
                                         const std::function<bool(const BSplineCurve&)>& acceptable);

// Knot redistribution where the band allows: the adaptive fit's knots sit
// where its rounds of insertion put them, more than the band needs where
// the rounds overshot. Knots placed by the curve's own need instead (the
// density |C''''|^(1/4) of the accepted curve, estimated from the jumps of
// its third derivative, solvers/knot_vector.h EquidistributedCubicKnots)
// are tried for fewer control points, the count bisected between 4 and the
// accepted fit's; the smallest whose re-fit is inside the band both ways
// and `acceptable` wins, within `max_trials` re-fits. Same contract and
// outcome as RemoveKnotsInsideBand (removed = control points saved).
KnotRemovalOutcome RedistributeKnotsInsideBand(
    const CurveFitter& fitter, const FitRequest& request, const BSplineCurve& accepted,
    const std::vector<double>& parameters, const PolylineDistanceField& field,
    double tolerance_mm, int max_trials, const KnotRefitOptions& refit,
    const std::function<bool(const BSplineCurve&)>& acceptable);

// A fit that holds the points but leaves the band between them by a little
// (outcome->path_off, by at most half the tolerance more) gets one more knot
// in each knot interval it leaves from and is re-fitted on those knots as a
// knot re-fit is (`refit`: samplings, minimax), up to `max_insertions` times
// and within the request's control-point cap. On success *outcome is accepted with that
// curve. The adaptive fit may stop short of this: its rounds end where the
// largest point residual stops falling, and those points are inside.
bool RescueOffPathFit(const CurveFitter& fitter, const PolylineDistanceField& field,
                      double tolerance_mm, const KnotRefitOptions& refit, int max_insertions,
                      BandFitOutcome* outcome);

}  // namespace tpfit
