#include "pipeline/subsection_division.h"

#include <glog/logging.h>

namespace tpfit {

bool SubsectionOptions::IsValid(std::string* why) const {
  if (min_points < 2) {
    if (why != nullptr) *why = "min_points must be >= 2";
    return false;
  }
  if (max_points < 2 * min_points - 1) {
    if (why != nullptr) *why = "max_points must be >= 2 * min_points - 1";
    return false;
  }
  return true;
}

std::vector<Subsection> DivideIntoSubsections(const std::vector<std::size_t>& hbp_positions,
                                              const std::vector<double>& compound,
                                              const SubsectionOptions& options) {
  std::string why;
  DCHECK(options.IsValid(&why)) << why;  // validated at the boundary
  std::vector<Subsection> out;
  if (compound.size() < 2) return out;
  CHECK_GE(hbp_positions.size(), 2u);
  CHECK_EQ(hbp_positions.front(), 0u);
  CHECK_EQ(hbp_positions.back(), compound.size() - 1);
  const std::size_t min_pts = static_cast<std::size_t>(options.min_points);
  const std::size_t max_pts = static_cast<std::size_t>(options.max_points);
  for (std::size_t h = 0; h + 1 < hbp_positions.size(); ++h) {
    const std::size_t end = hbp_positions[h + 1];
    std::size_t start = hbp_positions[h];
    CHECK_LT(start, end);
    bool at_hbp = true;
    while (end - start + 1 > max_pts) {
      // Allowed cuts c: this subsection has c - start + 1 in [min, max]
      // points and the rest end - c + 1 >= min points.
      const std::size_t lo = start + min_pts - 1;
      const std::size_t hi = std::min(start + max_pts - 1, end + 1 - min_pts);
      CHECK_LE(lo, hi);
      std::size_t best = hi;
      for (std::size_t c = hi; c-- > lo;) {
        if (compound[c] < compound[best]) best = c;
      }
      out.push_back({start, best, at_hbp, false});
      start = best;
      at_hbp = false;
    }
    out.push_back({start, end, at_hbp, true});
  }
  return out;
}

}  // namespace tpfit
