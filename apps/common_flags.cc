#include "apps/common_flags.h"

DEFINE_string(out, "", "output folder (created if missing)");
DEFINE_double(tolerance, 0.01, "tolerance band: max distance of every input point to the output, mm");
DEFINE_int32(threads, 0, "worker threads; 0 = all cores (results do not depend on it)");
DEFINE_bool(figures, true, "draw figures (PNG and SVG) with scripts/*.py and matplotlib");
