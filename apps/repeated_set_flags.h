#pragma once
// gflags keeps only the last value of a repeated string flag, so
// `--set a=1 --set b=2` would silently drop a=1. The command line is folded
// first: every --set value joins the first one's, comma-separated, so both
// are applied and a key given in two of them is the registry's "given
// twice" usage error.

#include <string>
#include <vector>

namespace tpfit::apps {

// `args` (flag names already spelled with underscores) with every `--set V`,
// `--set=V`, `-set V` and `-set=V` folded into one `--set=V1,V2,...` at the
// place of the first. A trailing `--set` without a value is left for gflags
// to report.
std::vector<std::string> JoinRepeatedSetFlags(const std::vector<std::string>& args);

}  // namespace tpfit::apps
