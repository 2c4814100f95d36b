#pragma once
// Status: the error type at I/O and parsing boundaries. Programmer errors use
// CHECK; geometry that may legitimately fail uses std::optional / TryX.

#include <string>
#include <utility>

namespace tpfit {

// Where in an input file something was found; line and column are 1-based,
// 0 means "not known".
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  // "file:line:column", dropping the parts that are not known.
  std::string ToString() const;
};

enum class StatusCode {
  kOk = 0,
  kInvalidInput,   // malformed G-code, bad values, bad configuration
  kIoError,        // a file that cannot be read or written
  kUnreachable,    // e.g. a tolerance the fit cannot meet
  kInternal,       // a failure that is not the input's fault
};

class [[nodiscard]] Status {
 public:
  Status() = default;
  static Status Ok() { return Status(); }
  static Status InvalidInput(std::string message) {
    return Status(StatusCode::kInvalidInput, std::move(message));
  }
  // "file:line:column: what"
  static Status InvalidInputAt(const SourceLocation& where, const std::string& what);
  static Status IoError(std::string message) {
    return Status(StatusCode::kIoError, std::move(message));
  }
  static Status Unreachable(std::string message) {
    return Status(StatusCode::kUnreachable, std::move(message));
  }
  static Status Internal(std::string message) {
    return Status(StatusCode::kInternal, std::move(message));
  }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

  // Exit code a command-line driver returns for this status (0 when ok).
  int ExitCode() const;

 private:
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

}  // namespace tpfit
