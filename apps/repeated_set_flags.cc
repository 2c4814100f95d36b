#include "apps/repeated_set_flags.h"

namespace tpfit::apps {

std::vector<std::string> JoinRepeatedSetFlags(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  std::vector<std::string> values;
  std::size_t first = std::string::npos;  // index in `out` of the folded flag
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool bare = a == "--set" || a == "-set";
    const bool joined = a.rfind("--set=", 0) == 0 || a.rfind("-set=", 0) == 0;
    if (!bare && !joined) {
      out.push_back(a);
      continue;
    }
    if (bare && i + 1 == args.size()) {
      out.push_back(a);
      continue;
    }
    std::string value = bare ? args[++i] : a.substr(a.find('=') + 1);
    if (first == std::string::npos) {
      first = out.size();
      out.emplace_back();
    }
    if (!value.empty()) values.push_back(std::move(value));
  }
  if (first != std::string::npos) {
    std::string flag = "--set=";
    for (std::size_t k = 0; k < values.size(); ++k) flag += (k ? "," : "") + values[k];
    out[first] = flag;
  }
  return out;
}

}  // namespace tpfit::apps
