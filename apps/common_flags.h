#pragma once
// Flags shared by several verbs. gflags are process-global, so a flag used
// by more than one verb is defined once here and declared by each verb.

#include <gflags/gflags.h>

DECLARE_string(out);        // output folder
DECLARE_double(tolerance);  // tolerance band half-width, mm
DECLARE_int32(threads);     // worker threads, 0 = all cores
DECLARE_bool(figures);      // draw figures (needs python3-matplotlib)
DECLARE_bool(solver_warnings);  // show Ceres step-failure warnings
