#include "pipeline/span_fit.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <optional>

#include "geometry/curve_polyline_bound.h"
#include "geometry/curve_progress.h"
#include "geometry/frenet.h"
#include "geometry/polyline.h"
#include "pipeline/band_fit.h"
#include "pipeline/blend_stage.h"
#include "pipeline/corner_breaks.h"
#include "pipeline/hbp_three_point_arc.h"
#include "pipeline/path_tangent.h"
#include "pipeline/subsection_fit.h"

namespace tpfit {
namespace {

// The discrete curvature 2 sin(theta_i) / |P_{i+1} - P_{i-1}| of the
// polyline at vertex i of p (the evaluation's estimator of a G01 path); 0 at
// an end, which has no turn.
double VertexCurvature(const std::vector<Eigen::Vector3d>& p, std::size_t i) {
  if (i == 0 || i + 1 >= p.size()) return 0.0;
  const Eigen::Vector3d a = p[i] - p[i - 1], b = p[i + 1] - p[i];
  const double base = (p[i + 1] - p[i - 1]).norm();
  if (!(a.norm() > 0.0) || !(b.norm() > 0.0) || !(base > 0.0)) return 0.0;
  return 2.0 * a.cross(b).norm() / (a.norm() * b.norm()) / base;
}

// Largest vertex curvature of the points, at least the curvature of a
// circle through the span's ends of radius equal to its chord (so a
// straight span still admits a gentle curve).
double PolylineCurvature(const std::vector<Eigen::Vector3d>& p) {
  double k = 0.0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) k = std::max(k, VertexCurvature(p, i));
  const double chord = (p.back() - p.front()).norm();
  return chord > 0.0 ? std::max(k, 1.0 / chord) : k;
}

// How sharp a span's curve may turn: `inside` everywhere, and near a corner
// end (within `radius_mm` of it) as sharp as the input turns at that corner.
struct CurvatureCeiling {
  double inside = 0.0;
  struct Corner {
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    double radius_mm = 0.0;
    double ceiling = 0.0;
  };
  std::vector<Corner> corners;

  double At(const Eigen::Vector3d& x) const {
    double k = inside;
    for (const Corner& c : corners) {
      if ((x - c.at).norm() <= c.radius_mm) k = std::max(k, c.ceiling);
    }
    return k;
  }
};

// The largest curvature of a cubic above its ceiling, sampled per knot span:
// `*excess` the worst ratio curvature / ceiling, `*k_max` that curvature.
// 32 samples a span: with 8, fits through stellabee's narrow height-field
// Vs peaked between samples, and at 2 eps its output turned sharper than
// its input (21.6 against 19.7 1/mm; 19.2 with 32, for the same blocks and
// no measurable fit time on tiger at 0.001 mm).
void SampledCurvatureExcess(const BSplineCurve& c, const CurvatureCeiling& ceiling,
                            double* excess, double* k_max) {
  constexpr int kPerSpan = 32;
  const std::vector<double> b = c.Breakpoints();
  *excess = 0.0;
  *k_max = 0.0;
  Eigen::Vector3d d[3];
  for (std::size_t s = 0; s + 1 < b.size(); ++s) {
    for (int j = 0; j <= kPerSpan; ++j) {
      c.EvaluateDerivatives(b[s] + (b[s + 1] - b[s]) * j / kPerSpan, 2, d);
      const double k = Curvature(d[1], d[2]);
      const double ratio = k / ceiling.At(d[0]);
      if (!(ratio <= *excess)) {
        *excess = ratio;
        *k_max = k;
      }
    }
  }
}

// True when every point of [a, b] lies within `tolerance_mm` of the chord
// from point a to point b. Then the chord is inside the band both ways: the
// polyline runs from one end of the chord to the other, so every chord point
// has a polyline point projecting onto it, no farther than the farthest
// vertex (the distance to a line is convex along each segment).
bool WithinBandOfChord(const std::vector<Eigen::Vector3d>& p, std::size_t a, std::size_t b,
                       double tolerance_mm) {
  for (std::size_t i = a + 1; i < b; ++i) {
    if (!(PointSegmentDistance(p[i], p[a], p[b]) <= tolerance_mm)) return false;
  }
  return (p[b] - p[a]).norm() > 0.0;
}

// Unit direction in which a clamped curve leaves its start (or arrives at
// its end): along its first (last) control polygon leg of non-zero length;
// zero when all control points coincide.
Eigen::Vector3d ClampedEndDirection(const BSplineCurve& c, bool at_end) {
  const std::vector<Eigen::Vector3d>& q = c.control_points;
  const std::size_t n = q.size();
  for (std::size_t k = 1; k < n; ++k) {
    const Eigen::Vector3d leg = at_end ? q[n - 1] - q[n - 1 - k] : q[k] - q[0];
    if (leg.norm() > 0.0) return leg.normalized();
  }
  return Eigen::Vector3d::Zero();
}

// Whether a span end along `dir` turns from the move `across` the corner by
// more than `slack_rad` beyond what the span's own leg there turns from it.
bool TurnsSharperThanLeg(const Eigen::Vector3d& dir, const Eigen::Vector3d& leg,
                         const Eigen::Vector3d& across, double slack_rad) {
  return AngleBetween(dir, across) > AngleBetween(leg, across) + slack_rad;
}

// Slack of the corner-turn test (rad): 1 mrad, so that a free end that
// happens to leave along its leg is not taken for a hook by rounding.
constexpr double kCornerTurnSlackRad = 1e-3;

struct RangeFitter {
  const RunPlan& plan;
  const FitPipelineOptions& options;
  const CurveFitter& fitter;
  double feed = 0.0;
  SpanFitResult* out = nullptr;
  std::size_t span_first = 0, span_last = 0;  // the span's ends (their tangents are optional)
  // Per piece of out->pieces: the reduced point range and the tangents its
  // fit was asked for (MeetPolylinesTangent re-fits with them).
  struct Range {
    std::size_t a = 0, b = 0;
    std::optional<Eigen::Vector3d> start_tangent, end_tangent;
  };
  std::vector<Range> ranges;

  void Push(FittedPiece piece, std::size_t a, std::size_t b,
            const std::optional<Eigen::Vector3d>& start_tangent,
            const std::optional<Eigen::Vector3d>& end_tangent) {
    out->pieces.push_back(std::move(piece));
    ranges.push_back({a, b, start_tangent, end_tangent});
  }

  FittedPiece Piece(FittedPiece::Kind kind, BSplineCurve curve, std::size_t a,
                    std::size_t b) const {
    FittedPiece p;
    p.kind = kind;
    p.curve = std::move(curve);
    p.feed_mm_per_min = feed;
    p.first_point = plan.pre.hbp.reduced_indices[a];
    p.last_point = plan.pre.hbp.reduced_indices[b];
    return p;
  }

  // One C2 fit of points [a, b] inside the band, refined where it leaves it.
  // `*inside_band` tells a rejection for its shape (inside the band) from
  // one that misses the band or fails.
  std::optional<BSplineCurve> TryFit(std::size_t a, std::size_t b,
                                     const std::optional<Eigen::Vector3d>& start_tangent,
                                     const std::optional<Eigen::Vector3d>& end_tangent,
                                     std::string* why, bool* inside_band) {
    *inside_band = false;
    const std::vector<Eigen::Vector3d> points(plan.pre.reduced_points.begin() + a,
                                              plan.pre.reduced_points.begin() + b + 1);
    const double tolerance = options.FitToleranceMm();
    const PolylineDistanceField field(points);
    BandFitOutcome fit = FitInsideBand(fitter, points, field, tolerance, options.band,
                                       start_tangent, end_tangent);
    out->stats.band_refinements += fit.refinements;
    KnotRefitOptions refit;
    refit.minimax_rounds = options.span.minimax_rounds;
    refit.path_samplings = options.span.knot_refit_path_samplings;
    if (!fit.accepted && !fit.fit_failed && options.span.path_rescue_insertions > 0 &&
        RescueOffPathFit(fitter, field, tolerance, refit, options.span.path_rescue_insertions,
                         &fit)) {
      ++out->stats.path_rescues;
    }
    if (fit.fit_failed) {
      *why = "fit failed (" + fit.fitter_message + ")";
      ++out->stats.direct_rejected_fit;
      return std::nullopt;
    }
    if (!fit.accepted) {
      *why = "off by " + std::to_string(fit.band.points_mm) + " mm (points to curve), " +
             std::to_string(fit.band.path_mm) + " mm (curve to polyline)";
      ++(fit.points_off ? out->stats.direct_rejected_points : out->stats.direct_rejected_path);
      return std::nullopt;
    }
    // A curve inside a wide band can still loop or kink within it; one that
    // turns sharper than the G01 points themselves is no gain. A curve that
    // leaves a chord of length h by the tolerance d turns at about 8 d / h^2:
    // that much is always allowed (h the median segment), so staying in the
    // band never counts as sharp. Near a corner the input itself turns by
    // the corner's angle: a free end (no tangent imposed) may turn as
    // sharply there, within the corner's segment, and the path is no
    // sharper than the input's. An imposed tangent that hooks is wrong.
    const double median = MedianSegmentLength(points);
    const double band_curvature = median > 0.0 ? 8.0 * tolerance / (median * median) : 0.0;
    // Sharper still, up to a second ratio, while below the run's sharpest
    // vertex: such a span turns nowhere sharper than its input does
    // somewhere in the run.
    CurvatureCeiling ceiling;
    const double own = PolylineCurvature(points);
    ceiling.inside = std::max(
        options.span.max_curvature_ratio * own + band_curvature,
        std::min(options.span.max_curvature_ratio_below_run_max * own + band_curvature,
                 plan.max_vertex_curvature_per_mm));
    const std::vector<Eigen::Vector3d>& all = plan.pre.reduced_points;
    const double zone = options.span.corner_zone_segments;
    if (a == span_first && !start_tangent && zone > 0.0) {
      ceiling.corners.push_back(
          {all[a], zone * (all[a + 1] - all[a]).norm(), VertexCurvature(all, a)});
    }
    if (b == span_last && !end_tangent && zone > 0.0) {
      ceiling.corners.push_back(
          {all[b], zone * (all[b] - all[b - 1]).norm(), VertexCurvature(all, b)});
    }
    const auto runs_back = [&](const BSplineCurve& c) {
      return options.span.reject_backtracking &&
             FirstBackwardParameter(c, field, tolerance).has_value();
    };
    *inside_band = true;
    if (runs_back(fit.curve)) {
      *why = "runs backwards inside the band";
      ++out->stats.span_rejected_backtracking;
      return std::nullopt;
    }
    double excess = 0.0, k = 0.0;
    SampledCurvatureExcess(fit.curve, ceiling, &excess, &k);
    if (excess <= 1.0) {
      const auto gentle = [&](const BSplineCurve& c) {
        double e = 0.0, kc = 0.0;
        SampledCurvatureExcess(c, ceiling, &e, &kc);
        return e <= 1.0 && !runs_back(c);
      };
      const KnotRemovalOutcome placed =
          RedistributeKnotsInsideBand(fitter, fit.request, fit.curve, fit.parameters, field,
                                      tolerance,
                                      options.span.knot_redistribution_trials,
                                      refit, gentle);
      const KnotRemovalOutcome fewer =
          RemoveKnotsInsideBand(fitter, fit.request, placed.curve, placed.parameters, field,
                                tolerance,
                                options.span.knot_removal_trials, refit,
                                gentle);
      out->stats.knots_removed += placed.removed + fewer.removed;
      return fewer.curve;
    }
    *why = "max curvature " + std::to_string(k) + " 1/mm, " + std::to_string(excess) +
           " x the points' ceiling there";
    ++out->stats.span_rejected_curvature;
    return std::nullopt;
  }

  // Whether the curve's end at the span's corner (at_end: its last point),
  // left free, turns that corner sharper than the input's own leg does.
  bool FreeEndTurnsSharper(const BSplineCurve& c, bool at_end) const {
    const std::vector<Eigen::Vector3d>& all = plan.pre.reduced_points;
    const std::size_t k = at_end ? span_last : span_first;
    if (at_end ? k + 1 >= all.size() : k == 0) return false;
    const Eigen::Vector3d leg = at_end ? all[k] - all[k - 1] : all[k + 1] - all[k];
    const Eigen::Vector3d across = at_end ? all[k + 1] - all[k] : all[k] - all[k - 1];
    const Eigen::Vector3d dir = ClampedEndDirection(c, at_end);
    if (!(dir.squaredNorm() > 0.0) || !(leg.squaredNorm() > 0.0) || !(across.squaredNorm() > 0.0)) {
      return false;
    }
    return TurnsSharperThanLeg(dir, leg, across, kCornerTurnSlackRad);
  }

  // A free end (no tangent imposed, at a corner) bends into the corner
  // within the band and can hook: cameo's at 2 eps arrived at a 42 deg
  // corner turned 96 deg from the move after it. Where it turns the corner
  // sharper than the input's leg does, the range is fitted again along that
  // leg; where that fails, the hooked fit is kept if it saves blocks and
  // reset if not (*c emptied: the caller treats it as a failed fit, halving
  // the range or keeping its moves as G1).
  // `start_tangent`, `end_tangent`: those c was fitted along; `first_start`,
  // `first_end`: those of the first try (a leg already tried there and failed
  // is not tried again).
  void StraightenHookedFreeEnds(std::size_t a, std::size_t b,
                                const std::optional<Eigen::Vector3d>& start_tangent,
                                const std::optional<Eigen::Vector3d>& end_tangent,
                                const std::optional<Eigen::Vector3d>& first_start,
                                const std::optional<Eigen::Vector3d>& first_end,
                                std::optional<BSplineCurve>* c) {
    const std::vector<Eigen::Vector3d>& all = plan.pre.reduced_points;
    const bool hooked_start = a == span_first && !start_tangent && FreeEndTurnsSharper(**c, false);
    const bool hooked_end = b == span_last && !end_tangent && FreeEndTurnsSharper(**c, true);
    if (!hooked_start && !hooked_end) return;
    const auto tried = [](const std::optional<Eigen::Vector3d>& t, const Eigen::Vector3d& leg) {
      return t.has_value() && t->dot(leg) > 1.0 - 1e-12;
    };
    std::optional<Eigen::Vector3d> s = start_tangent, e = end_tangent;
    if (hooked_start) s = (all[a + 1] - all[a]).normalized();
    if (hooked_end) e = (all[b] - all[b - 1]).normalized();
    const bool retried = (!hooked_start || tried(first_start, *s)) &&
                         (!hooked_end || tried(first_end, *e));
    std::string why;
    bool inside_band = false;
    std::optional<BSplineCurve> along_legs;
    if (retried) {
      why = "the first fit was along it";
    } else {
      along_legs = TryFit(a, b, s, e, &why, &inside_band);
    }
    if (along_legs) {
      ++out->stats.span_hooks_straightened;
      *c = std::move(along_legs);
      return;
    }
    // A hooked cubic with no fewer control points than its moves saves no
    // blocks over those moves, which as G1 turn as the input does.
    if ((*c)->control_points.size() >= b - a) {
      ++out->stats.span_hooks_to_g1;
      c->reset();
      return;
    }
    ++out->stats.span_hooks_kept;
    out->notes.push_back("points " + std::to_string(plan.pre.hbp.reduced_indices[a]) + "-" +
                         std::to_string(plan.pre.hbp.reduced_indices[b]) +
                         " kept with a free end turning its corner sharper than the input: no "
                         "fit along the leg (" + why + ")");
  }

  void FitRange(std::size_t a, std::size_t b, const std::optional<Eigen::Vector3d>& start_tangent,
                const std::optional<Eigen::Vector3d>& end_tangent, int depth) {
    ++out->stats.subsections;
    // Only a whole span: its ends are corners or run ends, so the line
    // meets its neighbours as the input did; a half would meet the other
    // half at a tangent estimated from the points, not the chord's.
    if (options.span.straight_lines && depth == 0 && b - a >= 2 &&
        WithinBandOfChord(plan.pre.reduced_points, a, b, options.FitToleranceMm())) {
      ++out->stats.line_subsections;
      Push(Piece(FittedPiece::Kind::kLine,
                 PolylineCurve({plan.pre.reduced_points[a], plan.pre.reduced_points[b]}), a, b),
           a, b, std::nullopt, std::nullopt);
      return;
    }
    std::string why = "fewer than 3 points";
    if (b - a >= 2) {
      bool inside_band = false;
      std::optional<BSplineCurve> c = TryFit(a, b, start_tangent, end_tangent, &why, &inside_band);
      // The one-sided tangents at the span's own ends only help a free end
      // not to curl; where they are wrong (at a cusp) the fit without them.
      const bool own_start = a == span_first && start_tangent.has_value();
      const bool own_end = b == span_last && end_tangent.has_value();
      std::optional<Eigen::Vector3d> used_start = start_tangent, used_end = end_tangent;
      if (!c && (own_start || own_end)) {
        bool retry_inside = false;
        if (own_start) used_start.reset();
        if (own_end) used_end.reset();
        c = TryFit(a, b, used_start, used_end, &why, &retry_inside);
        inside_band = inside_band || retry_inside;
      }
      if (c && options.span.refit_hooked_free_ends) {
        StraightenHookedFreeEnds(a, b, used_start, used_end, start_tangent, end_tangent, &c);
        if (!c) why = "a hooked free end and no fewer control points than moves";
      }
      if (c) {
        ++out->stats.cubic_subsections;
        Push(Piece(FittedPiece::Kind::kSubsection, std::move(*c), a, b), a, b, start_tangent,
             end_tangent);
        return;
      }
      const std::size_t min_points = static_cast<std::size_t>(options.span.min_split_points);
      const int max_depth = inside_band ? std::max(options.span.max_splits,
                                                   options.span.max_splits_inside_band)
                                        : options.span.max_splits;
      if (depth < max_depth && b - a + 1 >= 2 * min_points) {
        --out->stats.subsections;
        ++out->stats.soft_breaks;
        const std::size_t m = a + (b - a) / 2;
        out->notes.push_back("points " + std::to_string(plan.pre.hbp.reduced_indices[a]) + "-" +
                             std::to_string(plan.pre.hbp.reduced_indices[b]) +
                             " halved: span fit " + why);
        const Eigen::Vector3d t =
            LeastSquaresTangent(plan.pre.reduced_points, m, options.soft_break_tangent_window);
        std::optional<Eigen::Vector3d> mid;
        if (t.squaredNorm() > 0.0) mid = t;
        FitRange(a, m, start_tangent, mid, depth + 1);
        FitRange(m, b, mid, end_tangent, depth + 1);
        return;
      }
    }
    PushPolyline(a, b, "span fit " + why);
  }

  void PushPolyline(std::size_t a, std::size_t b, const std::string& why) {
    ++out->stats.polyline_subsections;
    FittedPiece p = Piece(FittedPiece::Kind::kPolyline, PolylinePiece(a, b), a, b);
    if (b - a >= 2) {
      out->notes.push_back("points " + std::to_string(p.first_point) + "-" +
                           std::to_string(p.last_point) + " kept as G1: " + why);
    }
    Push(std::move(p), a, b, std::nullopt, std::nullopt);
  }

  BSplineCurve PolylinePiece(std::size_t a, std::size_t b) const {
    return PolylineCurve(std::vector<Eigen::Vector3d>(plan.pre.reduced_points.begin() + a,
                                                      plan.pre.reduced_points.begin() + b + 1));
  }

  // A half fitted beside a half kept as G1 was fitted to the tangent shared
  // at their cut, estimated from the points, while the G1 half leaves the
  // cut along its first move: the joint would be a kink. Each such cubic is
  // fitted again with its end along the G1 move (a G1 joint); one that then
  // misses the band, or is too sharp, is kept as G1 too, which may expose
  // its other neighbour in turn. Span ends are corners and stay as they are.
  void MeetPolylinesTangent() {
    const std::vector<Eigen::Vector3d>& p = plan.pre.reduced_points;
    const auto is_polyline = [&](std::size_t i) {
      return out->pieces[i].kind == FittedPiece::Kind::kPolyline;
    };
    bool changed = true;
    while (changed) {
      changed = false;
      for (std::size_t i = 0; i < out->pieces.size(); ++i) {
        if (out->pieces[i].kind != FittedPiece::Kind::kSubsection) continue;
        Range r = ranges[i];
        const BSplineCurve& curve = out->pieces[i].curve;
        const bool fix_start = i > 0 && is_polyline(i - 1);
        const bool fix_end = i + 1 < out->pieces.size() && is_polyline(i + 1);
        if (!fix_start && !fix_end) continue;
        const double min_cos = std::cos(options.span.polyline_joint_angle_rad);
        bool kinked = false;
        if (fix_start) {
          const Eigen::Vector3d t = (p[r.a] - p[r.a - 1]).normalized();
          kinked = kinked || ClampedEndDirection(curve, false).dot(t) < min_cos;
          r.start_tangent = t;
        }
        if (fix_end) {
          const Eigen::Vector3d t = (p[r.b + 1] - p[r.b]).normalized();
          kinked = kinked || ClampedEndDirection(curve, true).dot(t) < min_cos;
          r.end_tangent = t;
        }
        if (!kinked) continue;
        std::string why;
        bool inside_band = false;
        std::optional<BSplineCurve> c =
            TryFit(r.a, r.b, r.start_tangent, r.end_tangent, &why, &inside_band);
        if (c) {
          ++out->stats.span_joint_refits;
          out->pieces[i].curve = std::move(*c);
          ranges[i] = r;
          continue;
        }
        if (!options.span.kinked_joint_to_g1) {
          ++out->stats.span_joint_kinks_kept;
          out->notes.push_back("points " + std::to_string(out->pieces[i].first_point) + "-" +
                               std::to_string(out->pieces[i].last_point) +
                               " kept kinked at its G1 neighbour: no fit tangent to it (" + why +
                               ")");
          continue;
        }
        ++out->stats.span_joint_fallbacks;
        --out->stats.cubic_subsections;
        ++out->stats.polyline_subsections;
        out->pieces[i].kind = FittedPiece::Kind::kPolyline;
        out->pieces[i].curve = PolylinePiece(r.a, r.b);
        ranges[i] = {r.a, r.b, std::nullopt, std::nullopt};
        out->notes.push_back("points " + std::to_string(out->pieces[i].first_point) + "-" +
                             std::to_string(out->pieces[i].last_point) +
                             " kept as G1: no fit tangent to its G1 neighbour (" + why + ")");
        changed = true;
      }
    }
  }
};

}  // namespace

double MaxVertexCurvature(const std::vector<Eigen::Vector3d>& points) {
  double k = 0.0;
  for (std::size_t i = 1; i + 1 < points.size(); ++i) k = std::max(k, VertexCurvature(points, i));
  return k;
}

std::vector<RunPlan::Span> PlanCornerSpans(const PreprocessedRun& pre, const G1Run& run,
                                           const FitPipelineOptions& options) {
  std::vector<std::size_t> feed_changes;
  for (std::size_t i = 0; i < pre.hbp.tags.size(); ++i) {
    if (pre.hbp.tags[i].source == HbpSource::kFeedChange) feed_changes.push_back(i);
  }
  const std::vector<std::size_t> breaks = IdentifyCornerBreaks(
      pre.reduced_points, feed_changes, options.tolerance_mm, options.span.corners);
  std::vector<RunPlan::Span> spans;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    RunPlan::Span span;
    span.first_point = breaks[k];
    span.last_point = breaks[k + 1];
    const std::size_t first_original = pre.hbp.reduced_indices[breaks[k]];
    if (first_original < run.feed_mm_per_min.size()) {
      span.feed_mm_per_min = run.feed_mm_per_min[first_original];
    }
    spans.push_back(span);
  }
  return spans;
}

namespace {

// Whether the corner at point `at`, between the span `leg` belongs to and
// the span that starts (starts_there) or ends there, may take the leg: not
// beside a single move much shorter than the leg (a micro move at a cusp,
// kept as that move and met by the tangent_to_polyline refit; a leg there
// only makes the first fit turn harder).
bool CornerMayTakeLeg(const RunPlan& plan, std::size_t at, bool starts_there, double leg_mm,
                      double min_neighbour_move_ratio) {
  const auto key = [&](const RunPlan::Span& o) { return starts_there ? o.first_point : o.last_point; };
  const auto it = std::lower_bound(plan.spans.begin(), plan.spans.end(), at,
                                   [&](const RunPlan::Span& o, std::size_t p) { return key(o) < p; });
  if (it == plan.spans.end() || key(*it) != at) return false;
  if (it->last_point - it->first_point >= 2) return true;
  const std::vector<Eigen::Vector3d>& all = plan.pre.reduced_points;
  const double single_move_mm = (all[it->last_point] - all[it->first_point]).norm();
  return single_move_mm >= min_neighbour_move_ratio * leg_mm;
}

// Slack of the tangent-line test (rad): a long move between collinear moves
// is a line too.
constexpr double kTangentLineSlackRad = 1e-3;
// The most a tangent line's end may turn (rad, 5.7 deg): half the angle of
// an arc chord running into it. More is a bend (a pocket wall into its
// floor) that the fit either side cannot leave along the line: at 2 eps
// without this cap flower's pocket walls met their floor lines at 55 deg
// kinks (C2 breaks 13 -> 187 against the rule off; 124 with the cap).
constexpr double kTangentLineMaxTurnRad = 0.1;

// The moves k (points k -> k + 1) of span [a, b] that are lines the path
// runs into tangent: at least `ratio` times the span's median move and
// `min_mm` long, and at each end inside the span turning no more than the
// vertex next to it does (as where CAM runs an arc into a line: the line's
// end turns half an arc chord's angle). A long chord of a curve turns more
// at its ends than its short neighbours do, by its own length times the
// curvature, and stays inside the cubic. `turn_rad`: the turning angle at
// each point (the preprocessing's, HbpResult::turn_angle_rad). Ascending;
// none when ratio is 0 or the span is one move.
std::vector<std::size_t> LongMovesInSpan(const std::vector<Eigen::Vector3d>& p,
                                         const std::vector<double>& turn_rad, std::size_t a,
                                         std::size_t b, double ratio, double min_mm) {
  std::vector<std::size_t> moves;
  if (!(ratio > 0.0) || b - a < 2) return moves;
  const double median =
      MedianSegmentLength(std::vector<Eigen::Vector3d>(p.begin() + a, p.begin() + b + 1));
  // Whether vertex v (an end of the move) turns no more than its neighbour
  // w away from the move; the span's ends are corners and say nothing.
  const auto tangent_at = [&](std::size_t v, std::size_t w) {
    if (v <= a || v >= b) return true;
    const double beside = w > a && w < b ? turn_rad[w] : 0.0;
    const double turn = turn_rad[v];
    return turn <= kTangentLineMaxTurnRad && turn <= beside + kTangentLineSlackRad;
  };
  for (std::size_t k = a; k < b; ++k) {
    const double length = (p[k + 1] - p[k]).norm();
    if (!(length >= ratio * median && length >= min_mm)) continue;
    if (tangent_at(k, k - 1) && tangent_at(k + 1, k + 2)) moves.push_back(k);
  }
  return moves;
}

}  // namespace

// One-sided tangents at the span's ends (from its own points only): a free
// cubic end with nothing to fair it curls within the band.
void SpanEndTangents(const RunPlan& plan, const RunPlan::Span& span,
                     const FitPipelineOptions& options, std::optional<Eigen::Vector3d>* start,
                     std::optional<Eigen::Vector3d>* end) {
  const std::size_t a = span.first_point, b = span.last_point;
  const std::vector<Eigen::Vector3d>& all = plan.pre.reduced_points;
  const SpanEndTangent rule = options.span.end_tangents;
  const auto unit = [](const Eigen::Vector3d& v) -> std::optional<Eigen::Vector3d> {
    if (!(v.squaredNorm() > 0.0)) return std::nullopt;
    return v.normalized();
  };
  if (rule == SpanEndTangent::kCornerLegs) {
    if (b - a >= 2) {
      *start = unit(all[a + 1] - all[a]);
      *end = unit(all[b] - all[b - 1]);
    }
    return;
  }
  if (b - a < 3 || options.soft_break_tangent_window <= 0) return;
  const std::vector<Eigen::Vector3d> points(all.begin() + a, all.begin() + b + 1);
  const int w = options.soft_break_tangent_window;
  const Eigen::Vector3d ts = LeastSquaresTangent(points, 0, w);  // unit, or zero
  const Eigen::Vector3d te = LeastSquaresTangent(points, points.size() - 1, w);
  if (ts.squaredNorm() > 0.0) *start = ts;
  if (te.squaredNorm() > 0.0) *end = te;
  if (rule != SpanEndTangent::kLegsWhereSharper) return;
  // At a corner (not a run end), the leg where the estimate would turn away
  // from the move on the corner's other side more than the leg does.
  const double ratio = options.span.leg_min_neighbour_move_ratio;
  const std::optional<Eigen::Vector3d> leg_start = unit(all[a + 1] - all[a]);
  const std::optional<Eigen::Vector3d> leg_end = unit(all[b] - all[b - 1]);
  if (a > 0 && *start && leg_start &&
      CornerMayTakeLeg(plan, a, /*starts_there=*/false, (all[a + 1] - all[a]).norm(), ratio)) {
    const Eigen::Vector3d before = all[a] - all[a - 1];
    if (TurnsSharperThanLeg(**start, *leg_start, before, 0.0)) *start = leg_start;
  }
  if (b + 1 < all.size() && *end && leg_end &&
      CornerMayTakeLeg(plan, b, /*starts_there=*/true, (all[b] - all[b - 1]).norm(), ratio)) {
    const Eigen::Vector3d after = all[b + 1] - all[b];
    if (TurnsSharperThanLeg(**end, *leg_end, after, 0.0)) *end = leg_end;
  }
}

SpanFitResult FitWholeSpan(const RunPlan& plan, const RunPlan::Span& span,
                           const FitPipelineOptions& options, const CurveFitter& fitter) {
  SpanFitResult out;
  RangeFitter f{plan, options, fitter, span.feed_mm_per_min, &out, span.first_point,
                span.last_point, {}};
  // Where a fit along the end tangents fails, none (FitRange).
  std::optional<Eigen::Vector3d> start, end;
  SpanEndTangents(plan, span, options, &start, &end);
  const std::size_t a = span.first_point, b = span.last_point;
  const std::vector<Eigen::Vector3d>& p = plan.pre.reduced_points;
  std::size_t from = a;
  std::optional<Eigen::Vector3d> from_tangent = start;
  for (std::size_t k :
       LongMovesInSpan(p, plan.pre.hbp.turn_angle_rad, a, b, options.span.long_line_moves,
                       options.span.long_line_min_mm)) {
    const Eigen::Vector3d along = (p[k + 1] - p[k]).normalized();
    if (k > from) f.FitRange(from, k, from_tangent, along, 0);
    ++out.stats.span_long_lines;
    f.Push(f.Piece(FittedPiece::Kind::kPolyline, f.PolylinePiece(k, k + 1), k, k + 1), k, k + 1,
           std::nullopt, std::nullopt);
    from = k + 1;
    from_tangent = along;
  }
  if (b > from) f.FitRange(from, b, from_tangent, end, 0);
  if (options.span.tangent_to_polyline) f.MeetPolylinesTangent();
  return out;
}

}  // namespace tpfit
