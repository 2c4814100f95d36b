#pragma once
// The fitted pieces as JSON, for `tpfit fit`'s spline output: everything
// needed to rebuild each curve exactly (17 significant digits), in mm.
//
// {
//   "length_units": "mm",
//   "program_units": "mm" | "inch",
//   "pieces": [
//     { "source_first_block": 12, "source_last_block": 340,
//       "feed_mm_per_min": 1200.0, "degree": 3,
//       "knots": [0, 0, 0, 0, 0.5, 1, 1, 1, 1],
//       "control_points": [[x, y, z], ...] }, ...
//   ]
// }
// Block indices are 0-based and inclusive, as in toolpath/toolpath.h.

#include <string>
#include <vector>

#include "base/json_writer.h"
#include "io/dialects/spline_piece.h"
#include "toolpath/toolpath.h"

namespace tpfit {

// One piece as a JSON object written into `json` (as a value).
void WriteSplinePieceJson(const SplinePiece& piece, const SourceBlockRange& source,
                          JsonWriter* json);

// The whole document; `sources` must have one entry per piece (CHECKed).
std::string SplinePiecesToJson(const std::vector<SplinePiece>& pieces,
                               const std::vector<SourceBlockRange>& sources,
                               LengthUnits program_units);

}  // namespace tpfit
