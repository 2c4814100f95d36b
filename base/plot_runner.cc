#include "base/plot_runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <mutex>

namespace tpfit {
namespace {

// Runs argv without a shell; returns the exit status (-1 when it cannot run).
int RunProcess(const std::vector<std::string>& argv, bool quiet) {
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (quiet) {
      // Silence "No module named matplotlib" while probing candidates.
      FILE* null = std::freopen("/dev/null", "w", stderr);
      (void)null;
    }
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

Status FindPlotInterpreter(std::string* interpreter) {
  static std::mutex mutex;
  static std::string cached;
  std::lock_guard<std::mutex> lock(mutex);
  if (!cached.empty()) {
    *interpreter = cached;
    return Status::Ok();
  }
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("TPFIT_PYTHON"); env != nullptr && *env != '\0') {
    candidates.push_back(env);
  }
  candidates.push_back("/usr/bin/python3");
  candidates.push_back("python3");
  std::string tried;
  for (const std::string& c : candidates) {
    // find_spec locates the package without importing it (an import costs
    // about a second, paid again by the script itself).
    if (RunProcess({c, "-c",
                    "import importlib.util, sys; "
                    "sys.exit(importlib.util.find_spec('matplotlib') is None)"},
                   /*quiet=*/true) == 0) {
      cached = c;
      *interpreter = c;
      return Status::Ok();
    }
    tried += (tried.empty() ? "" : ", ") + c;
  }
  return Status::Internal(
      "no Python interpreter with matplotlib found (tried " + tried +
      "); install Debian's python3-matplotlib (scripts/install-deps.sh does) or set "
      "TPFIT_PYTHON to an interpreter that has it");
}

Status RunPlotScript(const std::string& script_path, const std::vector<std::string>& args) {
  std::string interpreter;
  if (Status s = FindPlotInterpreter(&interpreter); !s.ok()) return s;
  std::vector<std::string> argv = {interpreter, script_path};
  argv.insert(argv.end(), args.begin(), args.end());
  const int rc = RunProcess(argv, /*quiet=*/false);
  if (rc != 0) {
    return Status::Internal("plot script " + script_path + " failed with exit code " +
                            std::to_string(rc));
  }
  return Status::Ok();
}

}  // namespace tpfit
