#include "apps/log_filter.h"

#include <glog/logging.h>

#include <atomic>
#include <cstdio>
#include <cstring>
#include <string>

namespace tpfit::apps {
namespace {

std::atomic<std::size_t> suppressed{0};

// Ceres's source file whose warnings are the recoverable step failures.
constexpr const char* kStepFailureFile = "levenberg_marquardt_strategy.cc";

class FilteringSink : public google::LogSink {
 public:
  explicit FilteringSink(bool show_solver_warnings) : show_(show_solver_warnings) {}

  void send(google::LogSeverity severity, const char* /*full_filename*/,
            const char* base_filename, int line, const google::LogMessageTime& time,
            const char* message, std::size_t message_len) override {
    if (!show_ && severity == google::GLOG_WARNING &&
        std::strcmp(base_filename, kStepFailureFile) == 0) {
      ++suppressed;
      return;
    }
    const std::string text =
        google::LogSink::ToString(severity, base_filename, line, time, message, message_len) +
        "\n";
    std::fwrite(text.data(), 1, text.size(), stderr);
  }

 private:
  bool show_;
};

}  // namespace

void InstallLogFilter(bool show_solver_warnings) {
  static FilteringSink sink(show_solver_warnings);
  // glog itself writes neither to stderr nor to files; the sink prints.
  FLAGS_logtostderr = false;
  FLAGS_alsologtostderr = false;
  FLAGS_stderrthreshold = google::NUM_SEVERITIES;
  for (int s = 0; s < google::NUM_SEVERITIES; ++s) google::SetLogDestination(s, "");
  google::AddLogSink(&sink);
}

std::size_t SuppressedSolverWarnings() { return suppressed.load(); }

}  // namespace tpfit::apps
