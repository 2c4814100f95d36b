#pragma once
// The verb table of the `tpfit` command. Each verb lives in its own
// cmd_<verb>.cc and registers itself with a file-scope TPFIT_REGISTER_COMMAND;
// main() only dispatches. gflags are parsed by main before the verb runs, so
// a verb reads FLAGS_x directly and gets its positional arguments.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "base/status.h"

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

// The verbs' two error exits. UsageError prints "tpfit <verb>: message" and
// the verb's usage line and returns 1; Fail prints "tpfit <verb>: message"
// and returns the status's exit code (README: 2 bad input, 3 I/O, ...).
int UsageError(const std::string& verb, const std::string& message);
int Fail(const std::string& verb, const Status& status);

}  // namespace tpfit::apps

#define TPFIT_CONCAT_INNER(a, b) a##b
#define TPFIT_CONCAT(a, b) TPFIT_CONCAT_INNER(a, b)
#define TPFIT_REGISTER_COMMAND(...)                                       \
  static const ::tpfit::apps::CommandRegistrar TPFIT_CONCAT(kRegistrar_, \
                                                            __LINE__)(::tpfit::apps::Command(__VA_ARGS__))
