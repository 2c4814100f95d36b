#pragma once
// Subsection division (paper section 2.3). Between two successive hard
// breaks the reduced points are cut into subsections of min_points to
// max_points points at "soft breaks": within the window of allowed cut
// positions the point with the lowest compound parameter P_c (ties: the
// latest, so that subsections are as long as allowed). A span between hard
// breaks of at most max_points points stays one subsection (also when it is
// shorter than min_points).
//
// Convention: subsections are inclusive index ranges [first, last] into the
// reduced points; adjacent subsections share their boundary point (a hard or
// soft break), so every reduced point belongs to exactly one subsection
// except boundary points, which belong to the two they join.

#include <cstddef>
#include <string>
#include <vector>

namespace tpfit {

struct SubsectionOptions {
  // Least points in a subsection cut at a soft break (points). Paper: 10.
  int min_points = 10;
  // Most points in a subsection (points). Paper: 30. Must be at least
  // 2 * min_points - 1 so that every long span can be cut.
  int max_points = 30;

  bool IsValid(std::string* why) const;
};

struct Subsection {
  std::size_t first = 0;  // reduced point position, a hard or soft break
  std::size_t last = 0;   // inclusive
  bool starts_at_hbp = false;
  bool ends_at_hbp = false;
  std::size_t num_points() const { return last - first + 1; }
};

// `hbp_positions`: increasing positions into the reduced points, containing
// 0 and compound.size() - 1. `compound`: P_c per reduced point.
std::vector<Subsection> DivideIntoSubsections(const std::vector<std::size_t>& hbp_positions,
                                              const std::vector<double>& compound,
                                              const SubsectionOptions& options);

}  // namespace tpfit
