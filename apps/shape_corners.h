#pragma once
// The shape corners by which a G01 program is judged (paper section 4: the
// hard breaks), in `tpfit eval` and on the input side of `tpfit fit --out`.
// They are found with the paper's identification at its default options,
// whatever the fit ran with, so the input's numbers are the same for every
// fit method and option set, and equal to `tpfit eval FILE`'s.

#include <cstddef>
#include <vector>

#include "toolpath/toolpath.h"

namespace tpfit::apps {

// Per run of `path`: indices into its points_mm.
std::vector<std::vector<std::size_t>> InputShapeCorners(const ToolPath& path, int threads);

}  // namespace tpfit::apps
