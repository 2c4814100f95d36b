#include "pipeline/hbp_identification.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/polyline.h"
#include "pipeline/hbp_three_point_arc.h"

namespace tpfit {
namespace {

// Point reduction piece by piece between feed changes, so that every feed
// change point survives. Returns indices into `points` and appends the
// positions (in the result) of the feed changes to `feed_positions`.
std::vector<std::size_t> ReduceByFeedPieces(const std::vector<Eigen::Vector3d>& points,
                                            const std::vector<double>& feed,
                                            double merge_distance_mm,
                                            std::vector<std::size_t>* feed_positions) {
  std::vector<std::size_t> cuts = {0};
  for (std::size_t k = 1; k < feed.size(); ++k) {
    if (feed[k] != feed[k - 1]) cuts.push_back(k);
  }
  cuts.push_back(points.size() - 1);
  std::vector<std::size_t> reduced;
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
    const Polyline piece(points.begin() + cuts[c], points.begin() + cuts[c + 1] + 1);
    const std::vector<std::size_t> kept = ReducePoints(piece, merge_distance_mm);
    for (std::size_t j = reduced.empty() ? 0 : 1; j < kept.size(); ++j) {
      reduced.push_back(cuts[c] + kept[j]);
    }
    if (c + 2 < cuts.size()) feed_positions->push_back(reduced.size() - 1);
  }
  return reduced;
}

double Sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

}  // namespace

const char* HbpSourceName(HbpSource source) {
  switch (source) {
    case HbpSource::kNone: return "none";
    case HbpSource::kRunEnd: return "run_end";
    case HbpSource::kFeedChange: return "feed_change";
    case HbpSource::kAbsolute: return "absolute";
    case HbpSource::kLongLine: return "long_line";
    case HbpSource::kLongOrUneven: return "long_or_uneven";
    case HbpSource::kCompound: return "compound";
  }
  return "unknown";
}

HbpResult IdentifyHardBreaks(const std::vector<Eigen::Vector3d>& points,
                             const std::vector<double>& feed_mm_per_min,
                             const HbpOptions& options) {
  std::string why;
  DCHECK(options.IsValid(&why)) << why;  // validated at the boundary
  CHECK(feed_mm_per_min.empty() || feed_mm_per_min.size() + 1 == points.size());
  HbpResult r;
  if (points.empty()) return r;
  if (points.size() == 1) {
    r.reduced_indices = {0};
    r.original_to_reduced = {0};
    r.simplified_positions = {0};
    r.hbp_positions = {0};
    r.hbp_indices = {0};
    r.tags.resize(1);
    r.tags[0].source = HbpSource::kRunEnd;
    r.turn_angle_rad = r.refined_angle_rad = r.compound = {0.0};
    return r;
  }

  // Step 1: reduction (index map kept) and simplification.
  std::vector<std::size_t> feed_positions;
  r.reduced_indices =
      ReduceByFeedPieces(points, feed_mm_per_min, options.merge_distance_mm, &feed_positions);
  r.original_to_reduced.resize(points.size());
  for (std::size_t k = 0, j = 0; k < points.size(); ++k) {
    while (j + 1 < r.reduced_indices.size() && r.reduced_indices[j + 1] <= k) ++j;
    r.original_to_reduced[k] = j;
  }
  const Polyline p = Gather(points, r.reduced_indices);
  const std::size_t n = p.size();
  r.simplified_positions = SimplifyPolyline(p, options.collinear_tolerance_mm);

  r.tags.assign(n, HbpTags{});
  r.turn_angle_rad.assign(n, 0.0);
  r.refined_angle_rad.assign(n, 0.0);
  r.compound.assign(n, 0.0);

  // isLongDis: every reduced point on a long simplified chord, and every
  // reduced segment inside it (long_segment[k]: segment k -> k+1).
  std::vector<bool> long_segment(n > 0 ? n - 1 : 0, false);
  for (std::size_t s = 0; s + 1 < r.simplified_positions.size(); ++s) {
    const std::size_t a = r.simplified_positions[s];
    const std::size_t b = r.simplified_positions[s + 1];
    if ((p[b] - p[a]).norm() < options.long_line_mm) continue;
    for (std::size_t k = a; k <= b; ++k) r.tags[k].is_long_dis = true;
    for (std::size_t k = a; k < b; ++k) long_segment[k] = true;
  }

  // Step 2.1: polyline angles and classification of interior points.
  std::vector<double> ratio(n, 1.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Vector3d in = p[i] - p[i - 1];
    const Eigen::Vector3d out = p[i + 1] - p[i];
    const double di = in.norm();
    const double di1 = out.norm();
    ratio[i] = std::max(di / di1, di1 / di);
    r.turn_angle_rad[i] = AngleBetween(in, out);
    HbpTags& t = r.tags[i];
    t.is_uneven = ratio[i] >= options.uneven_ratio;
    t.is_abs_hbp = r.turn_angle_rad[i] > options.abs_angle_rad;
    t.is_parallel = r.turn_angle_rad[i] < options.parallel_angle_rad;
    t.is_candidate = !t.is_abs_hbp && !t.is_parallel;
  }

  // Step 2.2: refinement of candidates and the compound parameter.
  std::vector<bool> promoted(n, false);
  double sum = 0.0, max_pc = 0.0;
  std::size_t counted = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    double theta = r.turn_angle_rad[i];
    if (r.tags[i].is_candidate) {
      const bool left = long_segment[i - 1] || r.tags[i - 1].is_uneven;
      const bool right = long_segment[i] || r.tags[i + 1].is_uneven;
      promoted[i] = left && right;
      // Next to a run end one arc is missing: it is replaced by the tangent
      // at P_i of the circle through P_{i-1}, P_i, P_{i+1}; with neither arc
      // (3-point runs) both tangents are the chord directions.
      const bool has_in = i >= 2, has_out = i + 2 < n;
      Eigen::Vector3d va = (p[i] - p[i - 1]).normalized();
      Eigen::Vector3d vb = (p[i + 1] - p[i]).normalized();
      if (has_in || has_out) {
        const Eigen::Vector3d mid = MiddleArcTangent(p[i - 1], p[i], p[i + 1]);
        va = has_in ? IncomingArcTangent(p[i - 2], p[i - 1], p[i], options.collinear_sine) : mid;
        vb = has_out ? OutgoingArcTangent(p[i], p[i + 1], p[i + 2], options.collinear_sine)
                     : mid;
      }
      theta = AngleBetween(va, vb);
      r.refined_angle_rad[i] = theta;
    }
    r.compound[i] = std::pow(2.0, Sign(ratio[i] - 2.0)) * theta * theta;
    // P_th over the points that are not isAbsHBP (breaks anyway): with them
    // the sharpest corner sets the threshold and hides every milder one.
    if (r.tags[i].is_abs_hbp) continue;
    sum += r.compound[i];
    max_pc = std::max(max_pc, r.compound[i]);
    ++counted;
  }
  r.compound_threshold = counted > 0 ? std::sqrt(sum / counted * max_pc) : 0.0;

  // Step 3: the hard breaks.
  r.tags[0].source = r.tags[n - 1].source = HbpSource::kRunEnd;
  for (std::size_t pos : feed_positions) r.tags[pos].source = HbpSource::kFeedChange;
  for (std::size_t i = 0; i < n; ++i) {
    HbpTags& t = r.tags[i];
    if (t.source != HbpSource::kNone) continue;
    if (t.is_abs_hbp) {
      t.source = HbpSource::kAbsolute;
    } else if (t.is_long_dis) {
      t.source = HbpSource::kLongLine;
    } else if (t.is_candidate && promoted[i]) {
      t.source = HbpSource::kLongOrUneven;
    } else if (t.is_candidate && r.compound[i] > r.compound_threshold &&
               r.refined_angle_rad[i] >= options.parallel_angle_rad) {
      t.source = HbpSource::kCompound;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (r.tags[i].source == HbpSource::kNone) continue;
    r.hbp_positions.push_back(i);
    r.hbp_indices.push_back(r.reduced_indices[i]);
  }
  return r;
}

}  // namespace tpfit
