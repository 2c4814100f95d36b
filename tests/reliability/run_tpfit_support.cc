#include "tests/reliability/run_tpfit_support.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

namespace tpfit::testing {
namespace {

pid_t Spawn(const std::vector<std::string>& args, const std::string& output_path) {
  std::vector<std::string> argv_storage = {TPFIT_BINARY};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(output_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

}  // namespace

ChildResult RunTpfit(const std::vector<std::string>& args, double timeout_seconds) {
  const std::filesystem::path log =
      std::filesystem::temp_directory_path() /
      ("tpfit_reliability_" + std::to_string(::getpid()) + ".log");
  ChildResult result;
  const pid_t pid = Spawn(args, log.string());
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(timeout_seconds);
  int status = 0;
  while (true) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      result.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!result.timed_out) {
    if (WIFSIGNALED(status)) {
      result.signalled = true;
      result.signal = WTERMSIG(status);
    } else {
      result.exit_code = WEXITSTATUS(status);
    }
  }
  result.output = ReadWholeFile(log);
  std::filesystem::remove(log);
  return result;
}

pid_t SpawnTpfit(const std::vector<std::string>& args) { return Spawn(args, "/dev/null"); }

std::filesystem::path FreshTempDir(const std::string& tag) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("tpfit_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string ReadWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteWholeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

bool ContainsNonFiniteNumber(const std::string& text) {
  auto is_word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t i = 0; i + 3 <= text.size(); ++i) {
    const std::string three = text.substr(i, 3);
    std::string lower;
    for (char c : three) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower != "nan" && lower != "inf") continue;
    const bool starts = i == 0 || !std::isalpha(static_cast<unsigned char>(text[i - 1]));
    std::size_t end = i + 3;
    if (lower == "inf" && text.compare(end, 5, "inity") == 0) end += 5;
    const bool ends = end >= text.size() || !is_word(text[end]);
    if (starts && ends) return true;
  }
  return false;
}

}  // namespace tpfit::testing
