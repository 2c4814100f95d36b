#pragma once
// The verb table of the `tpfit` command. Each verb lives in its own
// cmd_<verb>.cc and registers itself with a file-scope TPFIT_REGISTER_COMMAND;
// main() only dispatches. gflags are parsed by main before the verb runs, so
// a verb reads FLAGS_x directly and gets its positional arguments.

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace tpfit::apps {

// Returns the process exit code (0 on success).
using CommandFn = std::function<int(const std::vector<std::string>& positional)>;

struct Command {
  std::string name;
  std::string usage;    // one line: "tpfit eval FILE [--out DIR] ..."
  std::string summary;  // one sentence for `tpfit --help`
  CommandFn run;
};

std::map<std::string, Command>& CommandTable();

struct CommandRegistrar {
  explicit CommandRegistrar(Command command);
};

// Prints `message` to stderr prefixed with "tpfit <verb>: " and returns the
// exit code for `status`-like failures (usage errors give 1).
int UsageError(const std::string& verb, const std::string& message);

}  // namespace tpfit::apps

#define TPFIT_CONCAT_INNER(a, b) a##b
#define TPFIT_CONCAT(a, b) TPFIT_CONCAT_INNER(a, b)
#define TPFIT_REGISTER_COMMAND(...)                                       \
  static const ::tpfit::apps::CommandRegistrar TPFIT_CONCAT(kRegistrar_, \
                                                            __LINE__)(::tpfit::apps::Command(__VA_ARGS__))
