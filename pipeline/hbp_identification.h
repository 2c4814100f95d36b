#pragma once
// Hard Break Point identification for one G1 run (paper section 2.2).
//
// Step 1: point reduction (per constant-feed piece, so that feed changes
// survive), then Douglas-Peucker simplification of the reduced points. The
// simplification only serves to find long lines (isLongDis); the points
// passed on to subsections are the reduced ones.
// Step 2: per reduced point, the polyline turning angle theta_i and the
// segment lengths d_i = |P_i - P_{i-1}|, d_{i+1} give the tags isAbsHBP,
// isParallel, isHBPCandidate, isUneven; candidates are refined by the
// three-point-arc angle; the compound parameter P_c = 2^B theta^2 with
// B = sign(max(d_i/d_{i+1}, d_{i+1}/d_i) - 2) (theta: the refined angle for
// candidates, the polyline angle otherwise); P_th = sqrt(mean(P_c) max(P_c))
// over the run's interior points that are not isAbsHBP (a project decision:
// the paper's wording includes them, but then one sharp corner raises P_th
// above every milder corner, measured on the zigzag test path).
// Step 3: HBPs are the run ends, feed changes, isAbsHBP points, every point
// of a long line, candidates whose both adjacent segments are long or
// uneven-bordered (2.2a), and candidates with P_c > P_th whose refined angle
// is at least parallel_angle_rad (2.2c).

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "pipeline/hbp_options.h"

namespace tpfit {

// Why a point is a hard break (the first applicable source, in this order).
enum class HbpSource {
  kNone = 0,
  kRunEnd,
  kFeedChange,
  kAbsolute,       // isAbsHBP
  kLongLine,       // on a line with isLongDis
  kLongOrUneven,   // candidate, both neighbouring segments long/uneven (2.2a)
  kCompound,       // candidate with P_c > P_th (2.2c)
};
const char* HbpSourceName(HbpSource source);

// Per reduced point tags of section 2.2, step 2.1.
struct HbpTags {
  bool is_abs_hbp = false;
  bool is_parallel = false;
  bool is_candidate = false;
  bool is_long_dis = false;  // the point lies on a long line
  bool is_uneven = false;
  HbpSource source = HbpSource::kNone;  // kNone: not a hard break
};

struct HbpResult {
  // Reduced points: indices into the run's original points, increasing,
  // first and last always kept.
  std::vector<std::size_t> reduced_indices;
  // original_to_reduced[k]: the position j in reduced_indices of the last
  // kept point at or before original point k, so original point k is reduced
  // point j or was merged into the reduced segment (j, j+1).
  std::vector<std::size_t> original_to_reduced;
  // Douglas-Peucker survivors: positions into reduced_indices.
  std::vector<std::size_t> simplified_positions;
  // Hard breaks as positions into reduced_indices (increasing) and as
  // indices into the original run points.
  std::vector<std::size_t> hbp_positions;
  std::vector<std::size_t> hbp_indices;
  // Per reduced point (0 at the run ends): tags, polyline angle theta_i,
  // refined three-point-arc angle (candidates only, else 0), P_c.
  std::vector<HbpTags> tags;
  std::vector<double> turn_angle_rad;
  std::vector<double> refined_angle_rad;
  std::vector<double> compound;
  double compound_threshold = 0.0;  // P_th (rad^2)
};

// `feed_mm_per_min` is empty or has points.size() - 1 entries (the feed of
// the move ending at point k+1); a change between moves k-1 and k makes
// point k a hard break. CHECK-fails on invalid options.
HbpResult IdentifyHardBreaks(const std::vector<Eigen::Vector3d>& points,
                             const std::vector<double>& feed_mm_per_min,
                             const HbpOptions& options);

}  // namespace tpfit
