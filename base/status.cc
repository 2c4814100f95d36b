#include "base/status.h"

namespace tpfit {

std::string SourceLocation::ToString() const {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  return out;
}

Status Status::InvalidInputAt(const SourceLocation& where, const std::string& what) {
  return Status(StatusCode::kInvalidInput, where.ToString() + ": " + what);
}

int Status::ExitCode() const {
  switch (code_) {
    case StatusCode::kOk:
      return 0;
    case StatusCode::kInvalidInput:
      return 2;
    case StatusCode::kIoError:
      return 3;
    case StatusCode::kUnreachable:
      return 4;
    case StatusCode::kInternal:
      return 5;
  }
  return 5;
}

}  // namespace tpfit
