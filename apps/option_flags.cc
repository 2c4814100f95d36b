#include "apps/option_flags.h"

#include <gflags/gflags.h>

#include "apps/common_flags.h"
#include "experiments/fit_option_table.h"

DEFINE_string(set, "", "option overrides key=value,key=value (registry keys: --help-options)");
DEFINE_double(mu, 0.8, "spelling of --set preprocess.smoothing.mu (smoothing weight in [0,1])");

namespace tpfit::apps {

const std::vector<FlagSpelling>& FitFlagSpellings() {
  static const std::vector<FlagSpelling> spellings = {
      {"tolerance", "tolerance_mm"}, {"threads", "threads"}, {"mu", "preprocess.smoothing.mu"}};
  return spellings;
}

Status FitOptionsFromFlags(const std::vector<FlagSpelling>& spellings,
                           FitPipelineOptions* options) {
  OptionMap values;
  if (Status s = ParseOptionAssignments(FLAGS_set, &values); !s.ok()) return s;
  for (const FlagSpelling& spelling : spellings) {
    gflags::CommandLineFlagInfo info;
    if (!gflags::GetCommandLineFlagInfo(spelling.flag, &info) || info.is_default) continue;
    const std::string flag = std::string("--") + spelling.flag;
    if (values.count(spelling.key) > 0) {
      return Status::InvalidInput(flag + " and --set " + spelling.key +
                                  " both given; give one of them");
    }
    OptionValue value;
    if (Status s = ParseOptionValue(spelling.key, info.current_value, &value); !s.ok()) {
      return Status::InvalidInput(flag + ": " + s.message());
    }
    values[spelling.key] = value;
  }
  *options = FitPipelineOptions();
  if (Status s = ApplyFitOptions(values, options); !s.ok()) return s;
  return ValidateFitOptions(*options);
}

}  // namespace tpfit::apps
