#pragma once
// Builds the C2-stage fitter the options name: the project's Ceres fitter or
// one of the OpenCASCADE baselines, all behind CurveFitter.

#include <memory>
#include <string>
#include <vector>

#include "pipeline/fit_pipeline_options.h"
#include "solvers/curve_fitter.h"

namespace tpfit {

// nullptr for a name that is not built in (e.g. OCC names without OCC).
std::unique_ptr<CurveFitter> MakeFitter(const std::string& name,
                                        const CeresCurveFitterOptions& ceres_options);

// "ceres" followed by the OCC baselines compiled in.
std::vector<std::string> FitterNames();

}  // namespace tpfit
