#include "pipeline/subsection_fit.h"

#include <algorithm>
#include <cmath>

#include "geometry/curve_polyline_bound.h"
#include "geometry/point_curve_distance.h"
#include "pipeline/band_fit.h"
#include "geometry/polyline.h"
#include "pipeline/resample.h"
#include "solvers/control_point_fit.h"
#include "solvers/energy_weight_scaling.h"
#include "solvers/knot_vector.h"

namespace tpfit {
namespace {

struct PrefitCurve {
  BSplineCurve curve;
  // max |C(u_i) - x_i| at the re-projected u_i: an upper bound of every
  // point's distance to the curve.
  double max_residual_mm = 0.0;
};

// B-Spline0: a C1 cubic (double interior knots) through the smoothed points,
// ends fixed, the soft-break tangents imposed, with `target` control points.
// Its foot-point rounds end once every residual is within `accept_mm`, the
// share the caller accepts: further rounds change nothing it decides.
std::optional<PrefitCurve> Prefit(const PrefitOptions& options, const SubsectionFitInput& input,
                                  const std::vector<Eigen::Vector3d>& data, int target,
                                  double tolerance_mm, double accept_mm) {
  // UniformCubicKnots(m) has m - 4 interior knots; doubling them gives
  // 2m - 4 control points.
  const int m = std::max(4, (std::max(4, target) + 4) / 2);
  ControlPointFitInput fit;
  fit.points = data;
  fit.parameters = ChordLengthParameters(data);
  fit.knots = UniformCubicKnots(m);
  fit.double_interior_knots = true;
  fit.start_tangent = input.start_tangent;
  fit.end_tangent = input.end_tangent;
  const double length = CumulativeChordLength(data).back();
  ControlPointFitOptions fit_options = WithScaledEnergyWeights(options.fit, tolerance_mm, length);
  fit_options.target_residual_mm = accept_mm;
  const ControlPointFitOutput out = FitControlPoints(fit_options, fit);
  if (!out.usable) return std::nullopt;
  return PrefitCurve{out.curve, out.max_residual_mm};
}

// The smoothed points with every displacement from the original scaled by
// one factor so that none exceeds `limit_mm` (ends do not move).
std::vector<Eigen::Vector3d> LimitDisplacement(const SubsectionFitInput& input, double limit_mm,
                                               bool* scaled) {
  double worst = 0.0;
  for (std::size_t i = 0; i < input.original.size(); ++i) {
    worst = std::max(worst, (input.smoothed[i] - input.original[i]).norm());
  }
  *scaled = worst > limit_mm;
  if (!*scaled) return input.smoothed;
  const double f = limit_mm / worst;
  std::vector<Eigen::Vector3d> out(input.original.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = input.original[i] + f * (input.smoothed[i] - input.original[i]);
  }
  return out;
}

// A cubic with at least as many control points as the subsection has points
// compresses nothing and tends to wiggle between them; the polyline fallback
// is then the better output, so that is the cap.
// Samples added on long segments raise the cap by half their number: they
// stand for curve the points alone did not describe.
FitRequest MakeRequest(const std::vector<Eigen::Vector3d>& points, double tolerance_mm,
                       const SubsectionFitInput& input) {
  FitRequest r;
  const int n = static_cast<int>(input.original.size());
  const int added = std::max(0, static_cast<int>(points.size()) - n);
  r.max_control_points = std::max(4, n - 1 + added / 2);
  r.points = points;
  r.tolerance_mm = tolerance_mm;
  r.start_tangent = input.start_tangent;
  r.end_tangent = input.end_tangent;
  return r;
}

// The pipeline's own fits are cubic; a baseline may return another degree
// (OCC's variational fit needs degree 5 for C2), which is kept as a spline
// piece (only cubic pieces are blended; the g1 dialect writes any degree).
bool IsSplineCurve(const BSplineCurve& c) {
  std::string why;
  return c.degree >= 2 && c.IsValid(&why);
}

std::string BandMessage(const char* what, const BandDeviation& d) {
  return std::string(what) + " off by " + std::to_string(d.points_mm) + " mm (points to curve), " +
         std::to_string(d.path_mm) + " mm (curve to polyline)";
}

// The direct fit of the original points inside the band (pipeline/band_fit.h).
bool FitDirectInsideBand(const FitPipelineOptions& options, const CurveFitter& c2_fitter,
                         const SubsectionFitInput& input, const PolylineDistanceField& field,
                         double tolerance, SubsectionFitResult* result) {
  const BandFitOutcome fit = FitInsideBand(c2_fitter, input.original, field, tolerance,
                                           options.band, input.start_tangent, input.end_tangent);
  result->band_refinements += fit.refinements;
  if (fit.accepted) {
    result->path = SubsectionFitPath::kDirect;
    result->curve = fit.curve;
    result->max_deviation_mm = fit.band.points_mm;
    result->max_path_deviation_mm = fit.band.path_mm;
    return true;
  }
  if (fit.fit_failed) {
    result->message += "direct fit failed (" + fit.fitter_message + ")";
    result->direct_failed_fit = true;
  } else {
    result->message += BandMessage("direct fit", fit.band);
    (fit.points_off ? result->direct_failed_points : result->direct_failed_path) = true;
  }
  return false;
}

}  // namespace

const char* SubsectionFitPathName(SubsectionFitPath path) {
  switch (path) {
    case SubsectionFitPath::kSmoothedResampled:
      return "smoothed_resampled";
    case SubsectionFitPath::kDirect:
      return "direct";
    case SubsectionFitPath::kPolyline:
      return "polyline";
  }
  return "?";
}

BSplineCurve PolylineCurve(const std::vector<Eigen::Vector3d>& points) {
  BSplineCurve c;
  c.degree = 1;
  c.control_points = points;
  const std::vector<double> t = ChordLengthParameters(points);
  c.knots.reserve(points.size() + 2);
  c.knots.push_back(0.0);
  for (double v : t) c.knots.push_back(v);
  c.knots.push_back(1.0);
  return c;
}

double MaxDeviation(const BSplineCurve& curve, const std::vector<Eigen::Vector3d>& points) {
  double worst = 0.0;
  for (double d : DistancesToCurve(curve, points)) worst = std::max(worst, d);
  return worst;
}

SubsectionFitResult FitSubsection(const FitPipelineOptions& options, const CurveFitter& c2_fitter,
                                  const SubsectionFitInput& input) {
  const double tolerance = options.FitToleranceMm();
  SubsectionFitResult result;
  const int n = static_cast<int>(input.original.size());
  if (n >= 3) {
    const PolylineDistanceField field(input.original);
    // The paper's path: smoothed points -> B-Spline0 -> samples -> B-Spline1,
    // each stage within its share of the tolerance, B-Spline0 both ways.
    const std::vector<Eigen::Vector3d> smoothed = LimitDisplacement(
        input, options.smoothing_share * tolerance, &result.smoothing_scaled);
    std::vector<Eigen::Vector3d> samples = SegmentSampling(smoothed, options.band).Samples();
    double used_share = options.smoothing_share;
    if (options.prefit.enabled && n >= 4) {
      int target = static_cast<int>(std::lround(n * options.prefit.control_points_per_point));
      const double share = options.prefit.tolerance_share * tolerance;
      const PolylineDistanceField smoothed_field(smoothed);
      for (int attempt = 0; attempt <= options.prefit.max_refinements; ++attempt, target *= 2) {
        const std::optional<PrefitCurve> b0 =
            Prefit(options.prefit, input, smoothed, std::min(target, n), tolerance, share);
        // The fit's own residuals bound the distances from above, so the
        // exact check is needed only when they exceed the share.
        if (b0 && (b0->max_residual_mm <= share || MaxDeviation(b0->curve, smoothed) <= share) &&
            MeasureBand(b0->curve, smoothed_field, share).path_mm <= share) {
          samples = ResampleByChordDeviation(b0->curve, ResampleCount(n, options.resample),
                                             options.resample);
          used_share += options.prefit.tolerance_share;
          break;
        }
        if (target >= n) break;
      }
    }
    const FitResult c2 =
        c2_fitter.Fit(MakeRequest(samples, tolerance * (1.0 - used_share), input));
    if (c2.usable && IsSplineCurve(c2.curve)) {
      const BandDeviation band = MeasureBand(c2.curve, field, tolerance);
      if (band.Within(tolerance)) {
        result.path = SubsectionFitPath::kSmoothedResampled;
        result.curve = c2.curve;
        result.max_deviation_mm = band.points_mm;
        result.max_path_deviation_mm = band.path_mm;
        result.num_samples = static_cast<int>(samples.size());
        return result;
      }
      result.message = BandMessage("smoothed fit", band) + "; ";
      (band.points_mm > tolerance ? result.smoothed_failed_points : result.smoothed_failed_path) =
          true;
    } else {
      result.message = "smoothed fit failed (" + c2.message + "); ";
      result.smoothed_failed_fit = true;
    }
    // Fallback: the C2 fitter on the original points.
    if (FitDirectInsideBand(options, c2_fitter, input, field, tolerance, &result)) return result;
  } else {
    result.message = "fewer than 3 points";
  }
  result.path = SubsectionFitPath::kPolyline;
  result.curve = PolylineCurve(input.original);
  result.max_deviation_mm = 0.0;
  result.max_path_deviation_mm = 0.0;
  return result;
}

}  // namespace tpfit
