#pragma once
// Output files are written to a temporary file beside the target and renamed
// into place, so a reader (or a killed run) sees the old file or the new one,
// never half of one.

#include <cstddef>
#include <fstream>
#include <string>

#include "base/status.h"

namespace tpfit {

// Streams into "<path>.tmp.<pid>.<n>"; Commit() flushes, fsyncs and renames it
// to `path`, then fsyncs the directory (a rename is atomic but not durable
// until then). Destroying an uncommitted file removes the temporary (one
// left by a run killed with SIGKILL is removed by RemoveStaleTemporaries,
// which CheckOutputTarget calls). Commit refuses to
// replace anything but a regular file (CheckReplaceable), and failures name
// their cause (e.g. "No space left on device").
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

// Ok when `path` does not exist or is a regular file; otherwise an IoError
// naming what it is (a symbolic link, FIFO, device node or directory), which
// a rename would replace.
[[nodiscard]] Status CheckReplaceable(const std::string& path);

// Removes "<path>.tmp.<pid>.<n>" files whose process no longer exists (a
// run killed with SIGKILL cannot remove its own). Not done on every open:
// it reads the whole directory.
void RemoveStaleTemporaries(const std::string& path);

// Writes `content` to `path` atomically.
[[nodiscard]] Status WriteFileAtomically(const std::string& path, const std::string& content);

// Largest file ReadFile reads by default (1 GiB).
constexpr std::size_t kDefaultMaxReadBytes = std::size_t{1} << 30;

// Reads a whole file once, as one stable snapshot; the error names the path.
// Refused: more than `max_bytes` (so a device such as /dev/zero cannot fill
// memory), and a regular file that changes while it is read (its size,
// mtime or inode differ after the read, or fewer bytes came than it had):
// a torn copy of a file being rewritten is never taken for the file.
[[nodiscard]] Status ReadFile(const std::string& path, std::string* content,
                              std::size_t max_bytes = kDefaultMaxReadBytes);

// Creates a directory and its parents; ok when it already exists.
[[nodiscard]] Status MakeDirectories(const std::string& path);

}  // namespace tpfit
