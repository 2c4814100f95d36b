#include "apps/common_flags.h"

DEFINE_string(out, "", "output folder (created if missing)");
DEFINE_double(tolerance, 0.01,
              "tolerance band, mm (fit, compare: spelling of --set tolerance_mm; eval: the "
              "evaluation tolerance)");
DEFINE_int32(threads, 0,
             "worker threads; 0 = all cores (results do not depend on it; fit, compare: "
             "spelling of --set threads)");
DEFINE_bool(solver_warnings, false,
            "print Ceres's routine step-failure warnings (Levenberg-Marquardt retries them)");
DEFINE_bool(figures, true, "draw figures (PNG and SVG) with scripts/*.py and matplotlib");
