#pragma once
// Everything the preprocessing of paper section 2 is configured by: hard
// break identification, subsection division and point smoothing.

#include <string>

#include "pipeline/hbp_options.h"
#include "pipeline/subsection_division.h"
#include "solvers/smoothing_options.h"

namespace tpfit {

struct PreprocessOptions {
  HbpOptions hbp;
  SubsectionOptions subsections;
  SmoothingOptions smoothing;  // mu = 0.8, convex form, exact solver by default

  bool IsValid(std::string* why) const {
    return hbp.IsValid(why) && subsections.IsValid(why) && smoothing.IsValid(why);
  }
};

}  // namespace tpfit
