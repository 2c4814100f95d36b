#pragma once
// Runs the built tpfit executable (TPFIT_BINARY) as a child process with a
// time limit, capturing its combined stdout/stderr, and small file helpers
// shared by the reliability tests.

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace tpfit::testing {

// The CLI's exit codes (README: 1 usage, 2 bad input, 3 I/O error) and the
// timeout after which a child counts as hung.
constexpr int kExitUsage = 1;
constexpr int kExitInvalidInput = 2;
constexpr int kExitIoError = 3;
constexpr double kTimeoutSeconds = 120.0;

struct ChildResult {
  int exit_code = -1;     // valid when !signalled && !timed_out
  bool signalled = false;  // ended by a signal (a crash, or our SIGKILL)
  int signal = 0;
  bool timed_out = false;  // killed because it exceeded the limit
  std::string output;      // stdout and stderr, interleaved
};

// Runs TPFIT_BINARY with `args`; kills it after `timeout_seconds`.
ChildResult RunTpfit(const std::vector<std::string>& args, double timeout_seconds);

// Starts TPFIT_BINARY with `args` (output to /dev/null); returns its pid.
pid_t SpawnTpfit(const std::vector<std::string>& args);

// A fresh empty directory under the temp directory, named after `tag` and
// the process id.
std::filesystem::path FreshTempDir(const std::string& tag);

std::string ReadWholeFile(const std::filesystem::path& path);
void WriteWholeFile(const std::filesystem::path& path, const std::string& text);

// True when `text` contains a "nan" or "inf" number token (any case), as a
// printed double would show them; words such as "inflexion" do not count.
bool ContainsNonFiniteNumber(const std::string& text);

}  // namespace tpfit::testing
