#pragma once
// Name-based construction of the OpenCASCADE baselines with default options,
// for the command line, `tpfit compare` and the sweeps.

#include <memory>
#include <string>
#include <vector>

#include "solvers/curve_fitter.h"

namespace tpfit {

// "occ-bsc", "occ-p2b" or "occ-var" with default options; nullptr otherwise.
std::unique_ptr<CurveFitter> MakeOccFitter(const std::string& name);

// The names MakeOccFitter accepts, in a stable order.
std::vector<std::string> OccFitterNames();

}  // namespace tpfit
