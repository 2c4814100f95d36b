#pragma once
// Helpers of the end-to-end tests that run the tpfit binary (TPFIT_BINARY).

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace tpfit::test {

// The whole file, bytes as they are ("" when it cannot be read).
inline std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A path in the temporary directory, unique to this process, with nothing at
// it: `name`_<pid>, removed if a previous run left it. Not created, so that a
// test can see the command create it.
inline std::filesystem::path EmptiedTempPath(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

// Runs `tpfit ARGS` with stdout and stderr in `log`; returns the exit status
// (-1 when the process did not exit normally).
inline int RunTpfitCommand(const std::string& args, const std::filesystem::path& log) {
  const std::string command =
      std::string(TPFIT_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace tpfit::test
