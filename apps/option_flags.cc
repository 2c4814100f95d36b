#include "apps/option_flags.h"

#include <gflags/gflags.h>

#include <cstdlib>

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
  return FitOptionsFromFlags(spellings, {""}, "", options);
}

Status RefuseOptionFlags(const char* verb) {
  if (FLAGS_set.empty()) return Status::Ok();
  return Status::InvalidInput(std::string("--set: tpfit ") + verb + " reads no options");
}

Status FitOptionsFromFlags(const std::vector<FlagSpelling>& spellings,
                           const std::vector<std::string>& read_prefixes, const char* verb,
                           FitPipelineOptions* options) {
  OptionMap values;
  if (Status s = ParseOptionAssignments(FLAGS_set, &values); !s.ok()) return s;
  for (const auto& [key, value] : values) {
    bool read = false;
    for (const std::string& p : read_prefixes) read = read || key.compare(0, p.size(), p) == 0;
    if (!read) {
      std::string list;
      for (const std::string& p : read_prefixes) list += (list.empty() ? "" : ", ") + p;
      return Status::InvalidInput("--set '" + key + "': tpfit " + verb +
                                  " does not read it (it reads " + list + ")");
    }
  }
  for (const FlagSpelling& spelling : spellings) {
    gflags::CommandLineFlagInfo info;
    if (!gflags::GetCommandLineFlagInfo(spelling.flag, &info) || info.is_default) continue;
    const std::string flag = std::string("--") + spelling.flag;
    if (values.count(spelling.key) > 0) {
      return Status::InvalidInput(flag + " and --set " + spelling.key +
                                  " both given; give one of them");
    }
    std::string text = info.current_value;
    if (spelling.scale != 1.0) {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0') {
        return Status::InvalidInput(flag + ": '" + text + "' is not a number");
      }
      text = OptionValueText(v * spelling.scale);
    }
    OptionValue value;
    if (Status s = ParseOptionValue(spelling.key, text, &value); !s.ok()) {
      return Status::InvalidInput(flag + ": " + s.message());
    }
    values[spelling.key] = value;
  }
  *options = FitPipelineOptions();
  if (Status s = ApplyFitOptions(values, options); !s.ok()) return s;
  return ValidateFitOptions(*options);
}

}  // namespace tpfit::apps
