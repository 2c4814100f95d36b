#include "base/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace tpfit {
namespace {

std::string TempPathFor(const std::string& path) {
  static std::atomic<int> counter{0};
  std::ostringstream s;
  s << path << ".tmp." << ::getpid() << "." << counter++;
  return s.str();
}

// Flushes the file's data to disk so that the rename publishes complete bytes.
bool SyncFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

}  // namespace

AtomicOutputFile::AtomicOutputFile(std::string path)
    : path_(std::move(path)), temp_path_(TempPathFor(path_)) {
  out_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    open_status_ = Status::IoError("cannot write '" + path_ + "': " + std::strerror(errno));
  }
}

AtomicOutputFile::~AtomicOutputFile() {
  if (!committed_) {
    out_.close();
    std::remove(temp_path_.c_str());
  }
}

Status AtomicOutputFile::Commit() {
  if (!open_status_.ok()) return open_status_;
  out_.flush();
  const bool stream_ok = static_cast<bool>(out_);
  out_.close();
  if (!stream_ok || !SyncFile(temp_path_)) {
    std::remove(temp_path_.c_str());
    return Status::IoError("writing '" + path_ + "' failed");
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temp_path_.c_str());
    return Status::IoError("cannot rename into '" + path_ + "': " + why);
  }
  committed_ = true;
  return Status::Ok();
}

Status WriteFileAtomically(const std::string& path, const std::string& content) {
  AtomicOutputFile file(path);
  if (!file.open_status().ok()) return file.open_status();
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  return file.Commit();
}

Status ReadFile(const std::string& path, std::string* content) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return Status::IoError(path + ": is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError(path + ": cannot open: " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return Status::IoError(path + ": read failed");
  *content = s.str();
  return Status::Ok();
}

Status MakeDirectories(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) return Status::IoError("cannot create directory '" + path + "': " + ec.message());
  return Status::Ok();
}

}  // namespace tpfit
