#pragma once
// Helpers of the end-to-end tests that run the tpfit binary (TPFIT_BINARY).

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

namespace tpfit::test {

// The whole file, bytes as they are ("" when it cannot be read).
inline std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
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
