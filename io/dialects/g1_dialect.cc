#include "io/dialects/g1_dialect.h"

#include <glog/logging.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "geometry/bspline_kernel.h"

namespace tpfit {
namespace {

// One polynomial piece of the curve: the knot span `span` and its local
// control points, evaluated on the span's own polynomial (so that at the
// right end of the span we get the left limit, not the next span's values).
class SpanEvaluator {
 public:
  SpanEvaluator(const BSplineCurve& curve, int span) : curve_(curve), span_(span) {
    for (int j = 0; j <= curve.degree; ++j) {
      local_[j] = curve.control_points[span - curve.degree + j];
    }
  }

  void Derivatives(double u, int order, Eigen::Vector3d* out) const {
    EvaluateSpanDerivatives<double, Eigen::Vector3d>(curve_.knots.data(), curve_.degree, span_, u,
                                                     local_.data(), order, out);
  }
  Eigen::Vector3d Point(double u) const {
    Eigen::Vector3d d[1];
    Derivatives(u, 0, d);
    return d[0];
  }

  // An upper bound of the distance between C(u), u in [a, b], and the chord
  // from C(a) to C(b); see the header for the derivation.
  double ChordDeviationBound(double a, double b) const {
    const int p = curve_.degree;
    if (p < 2) return 0.0;
    const double h = b - a;
    std::array<Eigen::Vector3d, kMaxBSplineDegree + 1> da, db;
    Derivatives(a, p <= 3 ? 2 : p, da.data());
    Derivatives(b, 2, db.data());
    if (p > 3) {
      double bound = 0.0, power = 1.0, factorial = 1.0;
      for (int k = 2; k <= p; ++k) {
        bound += da[k].norm() * power / factorial;
        power *= h;
        factorial *= (k - 1);
      }
      return h * h / 8.0 * bound;
    }
    const double full = h * h / 8.0 * std::max(da[2].norm(), db[2].norm());
    const Eigen::Vector3d chord = db[0] - da[0];
    const double length = chord.norm();
    if (!(length > 1e-12)) return full;
    const Eigen::Vector3d t = chord / length;
    // C'' is affine here, so the norms of it and of its part across t are
    // largest at an end.
    const double across = std::max((da[2] - t.dot(da[2]) * t).norm(),
                                   (db[2] - t.dot(db[2]) * t).norm());
    // s(u) = t.(C(u) - C(a)): when s' = t.C' > 0 on [a, b], C runs forward
    // along the chord, its projection stays on the segment, and only the
    // part of C'' across the chord bends it away. s' is a polynomial of
    // degree <= 2 here and s'' = t.C'' is affine: s' is positive on [a, b]
    // iff it is at both ends and at an interior minimum (where s'' = 0).
    const double q_a = t.dot(da[1]), q_b = t.dot(db[1]);
    const double dq_a = t.dot(da[2]), dq_b = t.dot(db[2]);
    bool forward = q_a > 0.0 && q_b > 0.0;
    if (forward && dq_a < 0.0 && dq_b > 0.0) {
      const double third = (dq_b - dq_a) / h;  // the constant third derivative of s
      forward = q_a - dq_a * dq_a / (2.0 * third) > 0.0;
    }
    if (forward) return std::min(full, h * h / 8.0 * across);
    return full;
  }

 private:
  const BSplineCurve& curve_;
  const int span_;
  std::array<Eigen::Vector3d, kMaxBSplineDegree + 1> local_;
};

// Appends the cuts after `a` up to `end` (inclusive) of one span: from each
// cut, the longest step whose bound meets the tolerance (shrunk by the
// square-root rule, as the bound grows about like h^2).
void CutSpan(const SpanEvaluator& span, double a, double end, double tolerance_mm,
             std::vector<double>* cuts) {
  constexpr double kShrinkSafety = 0.95;
  while (a < end) {
    double h = end - a;
    for (;;) {
      const double bound = span.ChordDeviationBound(a, a + h);
      if (bound <= tolerance_mm) break;
      h *= std::min(kShrinkSafety, kShrinkSafety * std::sqrt(tolerance_mm / bound));
    }
    const double b = (a + h >= end) ? end : a + h;
    CHECK_GT(b, a) << "chord tolerance too small for the curve's curvature";
    cuts->push_back(b);
    a = b;
  }
}

}  // namespace

bool G1DialectOptions::IsValid(std::string* why) const {
  if (!(chord_tolerance_mm > 0.0) || !std::isfinite(chord_tolerance_mm)) {
    if (why) *why = "chord_tolerance_mm must be positive, got " + std::to_string(chord_tolerance_mm);
    return false;
  }
  if (!(max_segment_length_mm >= 0.0) || !std::isfinite(max_segment_length_mm)) {
    if (why) {
      *why = "max_segment_length_mm must be >= 0 (0 = no limit), got " +
             std::to_string(max_segment_length_mm);
    }
    return false;
  }
  return true;
}

std::vector<double> G1CutParameters(const BSplineCurve& curve, const G1DialectOptions& options) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  const std::vector<double> breaks = curve.Breakpoints();
  CHECK_GE(breaks.size(), 2u);
  std::vector<double> cuts;
  cuts.reserve(4 * breaks.size());
  cuts.push_back(breaks.front());
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const SpanEvaluator span(curve, FindSpan(curve.knots, curve.degree, breaks[i]));
    const std::size_t first = cuts.size();
    CutSpan(span, breaks[i], breaks[i + 1], options.chord_tolerance_mm, &cuts);
    if (options.max_segment_length_mm <= 0.0) continue;
    // Split long chords in parameter until each is short enough; a part of
    // an interval keeps the chord bound of the whole.
    std::vector<double> refined;
    double a = cuts[first - 1];
    for (std::size_t k = first; k < cuts.size(); ++k) {
      std::vector<double> pending = {cuts[k]};
      while (!pending.empty()) {
        const double b = pending.back();
        const double chord = (span.Point(b) - span.Point(a)).norm();
        if (chord <= options.max_segment_length_mm) {
          refined.push_back(b);
          pending.pop_back();
          a = b;
          continue;
        }
        const int parts = std::max(2, static_cast<int>(std::ceil(chord / options.max_segment_length_mm)));
        const double step = (b - a) / parts;
        CHECK_GT(step, 0.0) << "max_segment_length_mm too small";
        // Push in reverse so the nearest cut is processed first.
        for (int j = parts - 1; j >= 1; --j) pending.push_back(a + j * step);
      }
    }
    cuts.resize(first);
    cuts.insert(cuts.end(), refined.begin(), refined.end());
  }
  return cuts;
}

void AppendG1Piece(const SplinePiece& piece, const G1DialectOptions& options,
                   const GcodeFormat& format, std::vector<std::string>* lines) {
  const BSplineCurve& curve = piece.curve;
  const std::vector<double> cuts = G1CutParameters(curve, options);
  // Grow geometrically: an exact reserve per piece reallocates the whole
  // line list for every piece, quadratic in a run of many short pieces (a
  // 10^5-point collinear run fitted at 4.7k points/s).
  const std::size_t needed = lines->size() + cuts.size();
  if (needed > lines->capacity()) lines->reserve(std::max(needed, 2 * lines->capacity()));
  std::string line;
  int span_index = -1;
  std::unique_ptr<SpanEvaluator> span;
  for (std::size_t k = 1; k < cuts.size(); ++k) {
    Eigen::Vector3d point;
    if (k + 1 == cuts.size()) {
      point = curve.control_points.back();  // clamped: the exact end point
    } else {
      // The span holding cut k (a cut on a breakpoint gets the span it
      // opens; the curve is continuous, so either side gives the point).
      const int s = FindSpan(curve.knots, curve.degree, cuts[k]);
      if (s != span_index) {
        span_index = s;
        span = std::make_unique<SpanEvaluator>(curve, s);
      }
      point = span->Point(cuts[k]);
    }
    line.clear();
    line.append("G1");
    format.AppendXyz(point, &line);
    if (k == 1) format.AppendFeed(piece.feed_mm_per_min, &line);
    lines->push_back(line);
  }
}

std::vector<std::string> WriteG1Dialect(const std::vector<SplinePiece>& pieces,
                                        const G1DialectOptions& options,
                                        const GcodeFormat& format) {
  std::vector<std::string> lines;
  for (const SplinePiece& piece : pieces) AppendG1Piece(piece, options, format, &lines);
  return lines;
}

}  // namespace tpfit
