#pragma once
// The number format one G1 run is printed in. A run is printed in its own
// units, and its end point, which every later G91 move is relative to, must
// come back exactly as it was read: so a run gets at least the decimals of
// the input numbers that define its points.

#include "io/dialects/gcode_format.h"
#include "io/program.h"

namespace tpfit {

// The most digits after the point among the X/Y/Z numbers of `run`'s
// blocks, and the fewest that print its end point exactly (an axis the run
// does not name keeps a value read before the run).
int RunInputDecimals(const Program& program, const G1Run& run);

// `program_format` adapted to `run`: the run's units; the program's
// coordinate decimals, plus 2 for an inch run in an mm format (an inch
// digit is 25.4 times a mm digit); at least RunInputDecimals; at most
// kMaxPrintedDecimals.
GcodeFormat RunOutputFormat(const Program& program, const G1Run& run,
                            const GcodeFormat& program_format);

}  // namespace tpfit
