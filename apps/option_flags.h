#pragma once
// The verbs' option flags are spellings of registry keys
// (experiments/fit_option_table.h): `--tolerance 0.05` means
// `--set tolerance_mm=0.05`. A spelling counts only when it is given on the
// command line, so a default never overrides --set; the same key given both
// ways is a usage error. The options are validated once, after every
// override (threads included).

#include <string>
#include <vector>

#include "base/status.h"
#include "pipeline/fit_pipeline_options.h"

namespace tpfit::apps {

struct FlagSpelling {
  const char* flag;    // gflags name, without dashes
  const char* key;     // registry key
  double scale = 1.0;  // key value = flag value x scale (e.g. degrees -> rad)
};

// --tolerance, --threads and --mu, the spellings of tpfit fit and compare.
const std::vector<FlagSpelling>& FitFlagSpellings();

// Defaults, then --set, then the given spellings; then validation. Every
// failure is a usage error of the command line (InvalidInput naming the key).
[[nodiscard]] Status FitOptionsFromFlags(const std::vector<FlagSpelling>& spellings,
                                         FitPipelineOptions* options);

// The same, for a verb that reads only the keys starting with one of
// `read_prefixes` (a key equal to a prefix counts): --set of any other key
// is a usage error naming it, not silently ignored.
[[nodiscard]] Status FitOptionsFromFlags(const std::vector<FlagSpelling>& spellings,
                                         const std::vector<std::string>& read_prefixes,
                                         const char* verb, FitPipelineOptions* options);

// For a verb that reads no options: --set given is a usage error.
[[nodiscard]] Status RefuseOptionFlags(const char* verb);

}  // namespace tpfit::apps
