#include "pipeline/band_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "geometry/curve_distance_query.h"
#include "geometry/polyline.h"
#include "solvers/knot_vector.h"

namespace tpfit {

bool BandOptions::IsValid(std::string* why) const {
  if (!(long_segment_factor >= 0.0) || !std::isfinite(long_segment_factor)) {
    if (why != nullptr) *why = "band.long_segment_factor must be >= 0";
    return false;
  }
  if (max_refinements < 0 || max_refinements > 20) {
    if (why != nullptr) *why = "band.max_refinements must be in [0, 20]";
    return false;
  }
  if (max_samples_per_segment < 1 || max_samples_per_segment > 4096) {
    if (why != nullptr) *why = "band.max_samples_per_segment must be in [1, 4096]";
    return false;
  }
  return true;
}

BandDeviation MeasureBand(const BSplineCurve& curve, const PolylineDistanceField& polyline,
                          double tolerance_mm) {
  BandDeviation d;
  const CurveDistanceQuery query(curve);
  for (std::size_t i = 0; i < polyline.NumPoints(); ++i) {
    d.points_mm = std::max(d.points_mm, query.Project(polyline.Point(i)).distance_mm);
  }
  CurvePolylineBoundOptions options;
  options.resolution_mm = 1e-3 * tolerance_mm;
  options.accept_below_mm = tolerance_mm;
  CurvePolylineBound b = polyline.BoundCurve(curve, options, tolerance_mm);
  d.path_mm = b.upper_bound_mm;
  d.outside = std::move(b.outside);
  return d;
}

SegmentSampling::SegmentSampling(const std::vector<Eigen::Vector3d>& points,
                                 const BandOptions& options)
    : points_(points),
      pieces_(points.size() > 1 ? points.size() - 1 : 0, 1),
      max_pieces_(options.max_samples_per_segment + 1) {
  if (pieces_.empty() || !(options.long_segment_factor > 0.0)) return;
  std::vector<double> lengths(pieces_.size());
  for (std::size_t s = 0; s < pieces_.size(); ++s) lengths[s] = (points[s + 1] - points[s]).norm();
  const double median = MedianSegmentLength(points);
  if (!(median > 0.0)) return;
  for (std::size_t s = 0; s < pieces_.size(); ++s) {
    if (lengths[s] > options.long_segment_factor * median) {
      pieces_[s] = std::min(max_pieces_, static_cast<int>(std::ceil(lengths[s] / median)));
    }
  }
}

std::vector<Eigen::Vector3d> SegmentSampling::Samples() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(points_.size() + NumAdded());
  for (std::size_t s = 0; s < pieces_.size(); ++s) {
    out.push_back(points_[s]);
    for (int k = 1; k < pieces_[s]; ++k) {
      const double t = static_cast<double>(k) / pieces_[s];
      out.push_back((1.0 - t) * points_[s] + t * points_[s + 1]);
    }
  }
  if (!points_.empty()) out.push_back(points_.back());
  return out;
}

std::size_t SegmentSampling::NumAdded() const {
  std::size_t n = 0;
  for (int p : pieces_) n += p - 1;
  return n;
}

bool SegmentSampling::RefineWhere(const BSplineCurve& curve,
                                  const std::vector<std::pair<double, double>>& outside,
                                  const PolylineDistanceField& field) {
  if (pieces_.empty()) return false;
  std::vector<char> mark(pieces_.size(), 0);
  constexpr int kProbes = 5;  // curve points per interval mapped to their nearest segment
  for (const auto& [a, b] : outside) {
    int lo = static_cast<int>(pieces_.size()), hi = -1;
    for (int k = 0; k < kProbes; ++k) {
      const int s = field.NearestSegment(curve.Evaluate(a + (b - a) * k / (kProbes - 1.0)));
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    for (int s = lo; s <= hi; ++s) mark[s] = 1;
  }
  bool changed = false;
  for (std::size_t s = 0; s < pieces_.size(); ++s) {
    if (mark[s] && pieces_[s] < max_pieces_) {
      pieces_[s] = std::min(max_pieces_, 2 * pieces_[s]);
      changed = true;
    }
  }
  return changed;
}

BandFitOutcome FitInsideBand(const CurveFitter& fitter, const std::vector<Eigen::Vector3d>& points,
                             const PolylineDistanceField& field, double tolerance_mm,
                             const BandOptions& options,
                             const std::optional<Eigen::Vector3d>& start_tangent,
                             const std::optional<Eigen::Vector3d>& end_tangent) {
  BandFitOutcome out;
  SegmentSampling sampling(points, options);
  const int n = static_cast<int>(points.size());
  for (int round = 0;; ++round) {
    FitRequest request;
    request.points = sampling.Samples();
    request.tolerance_mm = tolerance_mm;
    request.start_tangent = start_tangent;
    request.end_tangent = end_tangent;
    request.max_control_points = std::max(4, n - 1 + static_cast<int>(sampling.NumAdded()) / 2);
    const FitResult fit = fitter.Fit(request);
    out.request = request;
    std::string why;
    if (!fit.usable || fit.curve.degree < 2 || !fit.curve.IsValid(&why)) {
      out.fit_failed = true;
      out.fitter_message = fit.message;
      return out;
    }
    out.band = MeasureBand(fit.curve, field, tolerance_mm);
    out.curve = fit.curve;
    out.parameters = fit.parameters;
    if (out.band.Within(tolerance_mm)) {
      out.accepted = true;
      return out;
    }
    // More samples on the chords cannot bring the points closer.
    out.points_off = out.band.points_mm > tolerance_mm;
    if (out.points_off || round >= options.max_refinements ||
        !sampling.RefineWhere(fit.curve, out.band.outside, field)) {
      out.path_off = !out.points_off;
      return out;
    }
    ++out.refinements;
  }
}

namespace {

// Interior knot positions of a cubic (indices into knots, simple knots only)
// ordered by how little removing them would change the curve.
std::vector<std::size_t> RemovalOrder(const BSplineCurve& c) {
  struct Candidate {
    std::size_t index;
    double score;
  };
  std::vector<Candidate> candidates;
  const std::vector<double>& k = c.knots;
  const std::size_t first = static_cast<std::size_t>(c.degree) + 1;
  const std::size_t last = k.size() - static_cast<std::size_t>(c.degree) - 1;  // exclusive
  Eigen::Vector3d left[4], right[4];
  for (std::size_t j = first; j < last; ++j) {
    if (!(k[j] > k[j - 1]) || !(k[j + 1] > k[j])) continue;  // keep multiple knots
    c.EvaluateDerivatives(0.5 * (k[j - 1] + k[j]), 3, left);
    c.EvaluateDerivatives(0.5 * (k[j] + k[j + 1]), 3, right);
    const double h = 0.5 * (k[j + 1] - k[j - 1]);
    candidates.push_back({j, (right[3] - left[3]).norm() * h * h * h});
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
  std::vector<std::size_t> order;
  for (const Candidate& c : candidates) order.push_back(c.index);
  return order;
}

// The points' feet on `c`, to start a re-fit from, while they stay in order
// (a loop can fold them; empty, i.e. chord length, then).
std::vector<double> OrderedFeet(const std::vector<Eigen::Vector3d>& points,
                                const BSplineCurve& c) {
  const CurveDistanceQuery query(c);
  std::vector<double> u;
  for (const Eigen::Vector3d& p : points) u.push_back(query.Project(p).parameter);
  if (!std::is_sorted(u.begin(), u.end())) u.clear();
  return u;
}

// The u_i to start a re-fit of `request` from: the accepted fit's own when
// it has them for every point, else the feet on `c`.
std::vector<double> StartParameters(const FitRequest& request, const BSplineCurve& c,
                                    const std::vector<double>& parameters) {
  return parameters.size() == request.points.size() ? parameters
                                                    : OrderedFeet(request.points, c);
}

// Adds to `trial` the midpoint of every pair of consecutive points whose
// parameters `u` bracket part of an `outside` interval of the curve. The
// points include every polyline vertex, so such a midpoint lies on the
// polyline. Its parameter is the pair's mean, its weight the pair's;
// `added` (parallel to trial->points) marks it. False when nothing was
// added.
bool SampleWhereOutside(const std::vector<std::pair<double, double>>& outside,
                        const std::vector<double>& u, FitRequest* trial,
                        std::vector<char>* added) {
  const std::size_t n = trial->points.size();
  if (outside.empty() || n < 2 || !std::is_sorted(u.begin(), u.end())) return false;
  const bool weighted = trial->point_weights.size() == n;
  std::vector<Eigen::Vector3d> points;
  std::vector<double> parameters, weights;
  std::vector<char> marks;
  for (std::size_t i = 0; i < n; ++i) {
    points.push_back(trial->points[i]);
    parameters.push_back(u[i]);
    marks.push_back((*added)[i]);
    if (weighted) weights.push_back(trial->point_weights[i]);
    if (i + 1 == n || !(u[i + 1] > u[i])) continue;
    const bool hit = std::any_of(outside.begin(), outside.end(), [&](const auto& iv) {
      return iv.first <= u[i + 1] && iv.second >= u[i];
    });
    if (!hit) continue;
    points.push_back(0.5 * (trial->points[i] + trial->points[i + 1]));
    parameters.push_back(0.5 * (u[i] + u[i + 1]));
    marks.push_back(1);
    if (weighted) weights.push_back(0.5 * (trial->point_weights[i] + trial->point_weights[i + 1]));
  }
  if (points.size() == n) return false;
  trial->points = std::move(points);
  trial->parameters = std::move(parameters);
  trial->point_weights = std::move(weights);
  *added = std::move(marks);
  return true;
}

// `request` re-fitted on `knots`: the fit when it is inside the band both
// ways and acceptable, with the parameters of request.points. A
// least-squares fit spends the band unevenly (a few points far out, most
// well inside); a fit that misses by less than half the tolerance again is
// re-weighted towards the minimax fit (Lawson: each point's weight times
// its residual, normalized) and tried again. A fit whose points are inside
// but whose curve leaves the band between them is fitted again with the
// polyline sampled there, as FitInsideBand samples the first fit.
// `first_fit`, if given, gets the first fit made (the request's points and
// weights on `knots`), whatever the outcome.
std::optional<FitResult> FitOnKnotsInsideBand(
    const CurveFitter& fitter, const FitRequest& request, std::vector<double> knots,
    const std::vector<double>& parameters, const PolylineDistanceField& field,
    double tolerance_mm, const KnotRefitOptions& refit,
    const std::function<bool(const BSplineCurve&)>& acceptable,
    FitResult* first_fit = nullptr) {
  constexpr double kReach = 1.5;  // x tolerance: a miss the re-weighting may close
  FitRequest trial = request;
  trial.knots = std::move(knots);
  trial.parameters = parameters;
  std::vector<char> added(request.points.size(), 0);
  int rounds = 0, samplings = 0;
  for (;;) {
    FitResult fit = fitter.Fit(trial);
    if (first_fit != nullptr && rounds == 0 && samplings == 0) *first_fit = fit;
    std::string why;
    if (!fit.usable || fit.curve.degree != 3 || !fit.curve.IsValid(&why)) return std::nullopt;
    const std::size_t n = trial.points.size();
    const BandDeviation band = MeasureBand(fit.curve, field, tolerance_mm);
    if (band.Within(tolerance_mm)) {
      if (!acceptable(fit.curve)) return std::nullopt;
      if (fit.parameters.size() == n && n != request.points.size()) {
        std::vector<double> own;
        for (std::size_t i = 0; i < n; ++i) {
          if (!added[i]) own.push_back(fit.parameters[i]);
        }
        fit.parameters = std::move(own);
      }
      return fit;
    }
    if (fit.parameters.size() != n) return std::nullopt;
    if (band.points_mm <= tolerance_mm && samplings < refit.path_samplings &&
        SampleWhereOutside(band.outside, fit.parameters, &trial, &added)) {
      ++samplings;
      continue;
    }
    if (rounds >= refit.minimax_rounds ||
        !(std::max(band.points_mm, band.path_mm) <= kReach * tolerance_mm)) {
      return std::nullopt;
    }
    ++rounds;
    if (trial.point_weights.size() != n) trial.point_weights.assign(n, 1.0);
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = (fit.curve.Evaluate(fit.parameters[i]) - trial.points[i]).norm();
      trial.point_weights[i] *= std::max(r, 0.01 * tolerance_mm);
      sum += trial.point_weights[i];
    }
    for (double& w : trial.point_weights) w *= static_cast<double>(n) / sum;
    trial.parameters = fit.parameters;
  }
}

// |C''''|^(1/4) per breakpoint interval of a cubic, from the jumps of its
// (piecewise constant) third derivative, each over the mean length of the
// two intervals it joins. The jumps of a fit on many knots alternate from
// knot to knot, so an interval takes the mean of the four nearest (on the
// test bump: 22 control points against 58 with only its own two). Floored
// at a tenth of the mean so that a straight stretch still gets knots in
// proportion to its length.
std::vector<double> KnotDensity(const BSplineCurve& c, const std::vector<double>& b) {
  const int n = static_cast<int>(b.size()) - 1;
  std::vector<Eigen::Vector3d> third(n);
  Eigen::Vector3d d[4];
  for (int s = 0; s < n; ++s) {
    c.EvaluateDerivatives(0.5 * (b[s] + b[s + 1]), 3, d);
    third[s] = d[3];
  }
  std::vector<double> jump(n + 1, 0.0);  // at breakpoint i (interior only)
  for (int i = 1; i < n; ++i) {
    jump[i] = (third[i] - third[i - 1]).norm() / (0.5 * (b[i + 1] - b[i - 1]));
  }
  constexpr int kHalfWindow = 2;  // jumps at breakpoints s-1 .. s+2 for interval s
  std::vector<double> density(n, 0.0);
  double mean = 0.0;
  for (int s = 0; s < n; ++s) {
    double sum = 0.0;
    int count = 0;
    for (int i = std::max(1, s - kHalfWindow + 1); i <= std::min(n - 1, s + kHalfWindow); ++i) {
      sum += jump[i];
      ++count;
    }
    density[s] = count > 0 ? std::pow(sum / count, 0.25) : 0.0;
    mean += density[s] * (b[s + 1] - b[s]);
  }
  const double floor = mean > 0.0 ? 0.1 * mean : 1.0;
  for (double& g : density) g = std::max(g, floor);
  return density;
}

}  // namespace

KnotRemovalOutcome RedistributeKnotsInsideBand(
    const CurveFitter& fitter, const FitRequest& request, const BSplineCurve& accepted,
    const std::vector<double>& parameters, const PolylineDistanceField& field,
    double tolerance_mm, int max_trials, const KnotRefitOptions& refit,
    const std::function<bool(const BSplineCurve&)>& acceptable) {
  KnotRemovalOutcome out;
  out.curve = accepted;
  out.parameters = parameters;
  if (!fitter.FitsOnGivenKnots() || accepted.degree != 3 || max_trials <= 0) return out;
  const std::vector<double> breakpoints = accepted.Breakpoints();
  const std::vector<double> density = KnotDensity(accepted, breakpoints);
  const std::vector<double> start = StartParameters(request, accepted, parameters);
  int lo = 4, hi = accepted.NumControlPoints() - 1;
  while (lo <= hi && out.trials < max_trials) {
    const int m = lo + (hi - lo) / 2;
    ++out.trials;
    std::optional<FitResult> fit =
        FitOnKnotsInsideBand(fitter, request, EquidistributedCubicKnots(breakpoints, density, m),
                             start, field, tolerance_mm, refit, acceptable);
    if (fit && fit->curve.NumControlPoints() < out.curve.NumControlPoints()) {
      out.curve = std::move(fit->curve);
      out.parameters = std::move(fit->parameters);
      hi = out.curve.NumControlPoints() - 1;
    } else {
      lo = m + 1;
    }
  }
  out.removed = accepted.NumControlPoints() - out.curve.NumControlPoints();
  return out;
}

KnotRemovalOutcome RemoveKnotsInsideBand(const CurveFitter& fitter, const FitRequest& request,
                                         const BSplineCurve& accepted,
                                         const std::vector<double>& accepted_parameters,
                                         const PolylineDistanceField& field, double tolerance_mm,
                                         int max_trials, const KnotRefitOptions& refit,
                                         const std::function<bool(const BSplineCurve&)>& acceptable) {
  KnotRemovalOutcome out;
  out.curve = accepted;
  out.parameters = accepted_parameters;
  if (!fitter.FitsOnGivenKnots() || accepted.degree != 3 || max_trials <= 0) return out;
  std::vector<double> parameters = StartParameters(request, accepted, accepted_parameters);
  std::size_t batch = std::numeric_limits<std::size_t>::max();
  while (out.trials < max_trials) {
    const std::vector<std::size_t> order = RemovalOrder(out.curve);
    batch = std::min(batch, order.size() / 2);
    if (batch == 0) break;
    std::vector<char> drop(out.curve.knots.size(), 0);
    std::size_t picked = 0;
    for (std::size_t j : order) {
      if (picked == batch) break;
      if (drop[j - 1] || drop[j + 1]) continue;  // no two neighbours at once
      drop[j] = 1;
      ++picked;
    }
    std::vector<double> knots;
    for (std::size_t j = 0; j < out.curve.knots.size(); ++j) {
      if (!drop[j]) knots.push_back(out.curve.knots[j]);
    }
    ++out.trials;
    std::optional<FitResult> fit =
        FitOnKnotsInsideBand(fitter, request, knots, parameters, field, tolerance_mm, refit,
                             acceptable);
    if (fit) {
      out.curve = std::move(fit->curve);
      out.parameters = std::move(fit->parameters);
      out.removed += static_cast<int>(picked);
      parameters = StartParameters(request, out.curve, out.parameters);
    } else {
      batch /= 2;
    }
  }
  return out;
}

bool RescueOffPathFit(const CurveFitter& fitter, const PolylineDistanceField& field,
                      double tolerance_mm, const KnotRefitOptions& refit, int max_insertions,
                      BandFitOutcome* outcome) {
  BandFitOutcome& o = *outcome;
  // Only a near miss: far off, the knots needed are many and the re-fits
  // rarely get inside (at 0.001 mm on tiger they cost a fifth of the fit).
  constexpr double kReach = 1.5;  // x tolerance
  if (o.accepted || !o.path_off || !fitter.FitsOnGivenKnots() || o.curve.degree != 3 ||
      o.parameters.size() != o.request.points.size() ||
      !(o.band.path_mm <= kReach * tolerance_mm)) {
    return false;
  }
  BSplineCurve curve = o.curve;
  std::vector<double> parameters = o.parameters;
  BandDeviation band = o.band;
  const auto always = [](const BSplineCurve&) { return true; };
  for (int insertion = 0; insertion < max_insertions; ++insertion) {
    // One knot in the middle of each knot interval the curve leaves from.
    std::vector<double> knots = curve.knots, added;
    for (const auto& [u0, u1] : band.outside) {
      const double u = 0.5 * (u0 + u1);
      const auto hi = std::upper_bound(knots.begin(), knots.end(), u);
      if (hi == knots.begin() || hi == knots.end()) continue;
      const double mid = 0.5 * (*(hi - 1) + *hi);
      if (std::find(added.begin(), added.end(), mid) == added.end()) added.push_back(mid);
    }
    if (added.empty()) return false;
    knots.insert(knots.end(), added.begin(), added.end());
    std::sort(knots.begin(), knots.end());
    if (static_cast<int>(knots.size()) - 4 > o.request.max_control_points) return false;
    // The re-fit's first, plain fit on these knots is where the next
    // insertion goes if it does not get inside.
    FitResult plain;
    const std::optional<FitResult> fit = FitOnKnotsInsideBand(
        fitter, o.request, knots, parameters, field, tolerance_mm, refit, always, &plain);
    if (fit) {
      o.accepted = true;
      o.path_off = false;
      o.curve = fit->curve;
      o.parameters = fit->parameters;
      o.band = MeasureBand(o.curve, field, tolerance_mm);
      return true;
    }
    std::string why;
    if (!plain.usable || plain.curve.degree != 3 || !plain.curve.IsValid(&why) ||
        plain.parameters.size() != o.request.points.size()) {
      return false;
    }
    curve = plain.curve;
    parameters = plain.parameters;
    band = MeasureBand(curve, field, tolerance_mm);
    if (band.points_mm > tolerance_mm) return false;
  }
  return false;
}

}  // namespace tpfit
