// tpfit: the command-line driver. Verbs register themselves (see
// command_registry.h); this file parses flags, dispatches and maps failures
// to exit codes. Flags live only in the apps/ drivers.

#include <gflags/gflags.h>
#include <glog/logging.h>

#include <algorithm>
#include <iostream>
#include <vector>
#include <string>

#include "apps/command_registry.h"
#include "apps/common_flags.h"
#include "apps/log_filter.h"
#include "apps/repeated_set_flags.h"
#include "experiments/fit_option_table.h"

namespace tpfit::apps {

std::map<std::string, Command>& CommandTable() {
  static std::map<std::string, Command> table;
  return table;
}

CommandRegistrar::CommandRegistrar(Command command) {
  const std::string name = command.name;
  CommandTable().emplace(name, std::move(command));
}

int UsageError(const std::string& verb, const std::string& message) {
  std::cerr << "tpfit " << verb << ": " << message << "\n";
  const auto it = CommandTable().find(verb);
  if (it != CommandTable().end()) std::cerr << "usage: " << it->second.usage << "\n";
  return 1;
}

int Fail(const std::string& verb, const Status& status) {
  std::cerr << "tpfit " << verb << ": " << status.message() << "\n";
  return status.ExitCode();
}

namespace {

std::string UsageText() {
  std::string text =
      "tpfit " TPFIT_VERSION
      ": tolerance-banded cubic B-spline fitting of G01 tool paths\n\n"
      "usage: tpfit <verb> [arguments] [--flags]\n\nverbs:\n";
  for (const auto& [name, command] : CommandTable()) {
    text += "  " + command.usage + "\n      " + command.summary + "\n";
  }
  text +=
      "\n`tpfit <verb> --help` lists every flag; flags are --name=value or --name value.\n"
      "`tpfit <verb> --help-options` lists every option key of --set and the configs.\n";
  return text;
}

// Whether the description of a flag says it belongs to `verb`: "fit: ..." or
// "fit, compare: ...".
bool DescribedForVerb(const std::string& description, const std::string& verb) {
  const std::size_t colon = description.find(':');
  if (colon == std::string::npos) return false;
  std::string owners = description.substr(0, colon);
  if (owners.find_first_not_of("abcdefghijklmnopqrstuvwxyz, ") != std::string::npos) return false;
  for (std::size_t at = 0; at <= owners.size();) {
    std::size_t end = owners.find(',', at);
    if (end == std::string::npos) end = owners.size();
    std::string name = owners.substr(at, end - at);
    name.erase(0, name.find_first_not_of(' '));
    if (name == verb) return true;
    at = end + 1;
  }
  return false;
}

// `tpfit <verb> --help`: the verb's own flags and the common ones, not the
// libraries' (glog's and gflags' own flags are under --helpfull).
std::string VerbHelp(const Command& command) {
  std::string own, common;
  std::vector<gflags::CommandLineFlagInfo> flags;
  gflags::GetAllFlags(&flags);
  for (const gflags::CommandLineFlagInfo& f : flags) {
    if (f.filename.find("apps/") == std::string::npos) continue;
    const bool shared = f.filename.find("apps/common_flags.cc") != std::string::npos ||
                        f.filename.find("apps/option_flags.cc") != std::string::npos;
    if (!shared && !DescribedForVerb(f.description, command.name)) continue;
    const std::string line = "  --" + f.name + " (" + f.type + ", default " +
                             (f.default_value.empty() ? "\"\"" : f.default_value) + ")\n      " +
                             f.description + "\n";
    (shared ? common : own) += line;
  }
  return "usage: " + command.usage + "\n" + command.summary + "\n\nflags of " + command.name +
         ":\n" + (own.empty() ? "  (none)\n" : own) + "\ncommon flags:\n" + common +
         "\n--help-options lists the option keys of --set; --helpfull lists every flag, "
         "the libraries' too.\n";
}

}  // namespace
}  // namespace tpfit::apps

int main(int argc, char** argv) {
  using tpfit::apps::CommandTable;
  gflags::SetUsageMessage(tpfit::apps::UsageText());
  gflags::SetVersionString(TPFIT_VERSION);
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ||
      std::string(argv[1]) == "help") {
    std::cout << tpfit::apps::UsageText();
    return argc < 2 ? 1 : 0;
  }
  const std::string verb = argv[1];
  const auto it = CommandTable().find(verb);
  if (it == CommandTable().end()) {
    std::cerr << "tpfit: unknown verb '" << verb << "'\n\n" << tpfit::apps::UsageText();
    return 1;
  }
  // Drop the verb and let gflags parse the rest; `--help` after a verb shows
  // that verb's flags (VerbHelp), `--helpfull` gflags' list of all.
  // Flags may be spelled with dashes (--allow-violations) or underscores
  // (gflags' own spelling); the name part is normalised to underscores.
  std::vector<std::string> storage;
  for (int i = 2; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help-options" || a == "--help_options") {
      std::cout << tpfit::FitOptionsHelp();
      return 0;
    }
    if (a == "--help" || a == "-h") {
      std::cout << tpfit::apps::VerbHelp(it->second);
      return 0;
    }
    if (a.size() > 2 && a[0] == '-') {
      const std::size_t start = a[1] == '-' ? 2 : 1;
      const std::size_t end = std::min(a.find('='), a.size());
      for (std::size_t k = start; k < end; ++k) {
        if (a[k] == '-') a[k] = '_';
      }
    }
    storage.push_back(a);
  }
  storage = tpfit::apps::JoinRepeatedSetFlags(storage);
  std::vector<char*> args;
  args.push_back(argv[0]);
  for (std::string& a : storage) args.push_back(a.data());
  int n = static_cast<int>(args.size());
  char** a = args.data();
  gflags::ParseCommandLineFlags(&n, &a, /*remove_flags=*/true);
  google::InitGoogleLogging(argv[0]);
  tpfit::apps::InstallLogFilter(FLAGS_solver_warnings);
  std::vector<std::string> positional(a + 1, a + n);
  const int code = it->second.run(positional);
  if (const std::size_t n_suppressed = tpfit::apps::SuppressedSolverWarnings(); n_suppressed > 0) {
    std::cerr << "tpfit: " << n_suppressed
              << " Ceres step failures (retried with more damping) not shown; "
                 "--solver_warnings shows them\n";
  }
  return code;
}
