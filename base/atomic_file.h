#pragma once
// Output files are written to a temporary file beside the target and renamed
// into place, so a reader (or a killed run) sees the old file or the new one,
// never half of one.

#include <fstream>
#include <string>

#include "base/status.h"

namespace tpfit {

// Streams into "<path>.tmp.<pid>.<n>"; Commit() flushes, fsyncs and renames it
// to `path`. Destroying an uncommitted file removes the temporary.
class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::string path);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  // The temporary could not be created when this is not ok.
  const Status& open_status() const { return open_status_; }
  std::ostream& stream() { return out_; }
  [[nodiscard]] Status Commit();

 private:
  std::string path_;
  std::string temp_path_;
  std::ofstream out_;
  Status open_status_;
  bool committed_ = false;
};

// Writes `content` to `path` atomically.
[[nodiscard]] Status WriteFileAtomically(const std::string& path, const std::string& content);

// Reads a whole file; the error names the path.
[[nodiscard]] Status ReadFile(const std::string& path, std::string* content);

// Creates a directory and its parents; ok when it already exists.
[[nodiscard]] Status MakeDirectories(const std::string& path);

}  // namespace tpfit
