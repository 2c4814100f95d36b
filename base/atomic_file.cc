#include "base/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <atomic>
#include <charconv>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace tpfit {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTempInfix = ".tmp.";

std::string TempPathFor(const std::string& path) {
  static std::atomic<int> counter{0};
  std::ostringstream s;
  s << path << kTempInfix << ::getpid() << "." << counter++;
  return s.str();
}

std::string DirectoryOf(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

// The pid in "<name>.tmp.<pid>.<n>" when `entry` is one of our temporaries
// for `name`, else 0.
long TempOwner(const std::string& entry, const std::string& name) {
  const std::string prefix = name + kTempInfix;
  if (entry.compare(0, prefix.size(), prefix) != 0) return 0;
  const std::string rest = entry.substr(prefix.size());
  const std::size_t dot = rest.find('.');
  if (dot == 0 || dot == std::string::npos || dot + 1 == rest.size()) return 0;
  if (rest.find_first_not_of("0123456789.") != std::string::npos ||
      rest.find('.', dot + 1) != std::string::npos) {
    return 0;
  }
  long pid = 0;  // from_chars: a digit string too long for a pid is no error
  const auto [ptr, ec] = std::from_chars(rest.data(), rest.data() + dot, pid);
  return ec == std::errc() && ptr == rest.data() + dot ? pid : 0;
}

// Flushes the file's data to disk so that the rename publishes complete
// bytes; returns 0 or the errno.
int SyncFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return errno;
  const int result = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  return result;
}

// A rename is atomic but not durable until its directory is synced.
int SyncDirectory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return errno;
  int result = ::fsync(fd) == 0 ? 0 : errno;
  if (result == EINVAL) result = 0;  // file systems that cannot sync a directory
  ::close(fd);
  return result;
}

// Why writing into `dir` failed: the errno when one was kept, else a full
// file system if that is the case.
std::string WriteFailureCause(const std::string& dir, int saved_errno) {
  struct statvfs fs_info {};
  if (::statvfs(dir.c_str(), &fs_info) == 0 && fs_info.f_bavail == 0) {
    return std::strerror(ENOSPC);
  }
  return saved_errno != 0 ? std::strerror(saved_errno) : "unknown cause";
}

}  // namespace

void RemoveStaleTemporaries(const std::string& path) {
  const std::string name = fs::path(path).filename().string();
  std::error_code ec;
  for (fs::directory_iterator it(DirectoryOf(path), ec), end; !ec && it != end; it.increment(ec)) {
    const long pid = TempOwner(it->path().filename().string(), name);
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      fs::remove(it->path(), ignored);
    }
  }
}

Status CheckReplaceable(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return Status::Ok();  // nothing there yet
  if (S_ISREG(st.st_mode)) return Status::Ok();
  const char* kind = S_ISLNK(st.st_mode)    ? "a symbolic link"
                     : S_ISDIR(st.st_mode)  ? "a directory"
                     : S_ISFIFO(st.st_mode) ? "a FIFO"
                     : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "a device node"
                                                                   : "not a regular file";
  return Status::IoError("'" + path + "' is " + kind +
                         "; only a regular file is replaced by an output");
}

AtomicOutputFile::AtomicOutputFile(std::string path)
    : path_(std::move(path)), temp_path_(TempPathFor(path_)) {
  errno = 0;
  out_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    open_status_ = Status::IoError("cannot write '" + path_ + "': " +
                                   WriteFailureCause(DirectoryOf(path_), errno));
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
  errno = 0;
  out_.flush();
  const int flush_errno = errno;
  const bool stream_ok = static_cast<bool>(out_);
  out_.close();
  const int sync_errno = stream_ok ? SyncFile(temp_path_) : 0;
  if (!stream_ok || sync_errno != 0) {
    std::remove(temp_path_.c_str());
    return Status::IoError("writing '" + path_ + "' failed: " +
                           WriteFailureCause(DirectoryOf(path_),
                                             stream_ok ? sync_errno : flush_errno));
  }
  if (Status s = CheckReplaceable(path_); !s.ok()) {
    std::remove(temp_path_.c_str());
    return s;
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temp_path_.c_str());
    return Status::IoError("cannot rename into '" + path_ + "': " + why);
  }
  committed_ = true;
  if (const int e = SyncDirectory(DirectoryOf(path_)); e != 0) {
    return Status::IoError("wrote '" + path_ + "' but could not sync its directory: " +
                           std::strerror(e));
  }
  return Status::Ok();
}

Status WriteFileAtomically(const std::string& path, const std::string& content) {
  AtomicOutputFile file(path);
  if (!file.open_status().ok()) return file.open_status();
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  return file.Commit();
}

namespace {

bool SameSnapshot(const struct stat& a, const struct stat& b) {
  return a.st_ino == b.st_ino && a.st_dev == b.st_dev && a.st_size == b.st_size &&
         a.st_mtim.tv_sec == b.st_mtim.tv_sec && a.st_mtim.tv_nsec == b.st_mtim.tv_nsec;
}

}  // namespace

Status ReadFile(const std::string& path, std::string* content, std::size_t max_bytes) {
  content->clear();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Status::IoError(path + ": cannot open: " + std::strerror(errno));
  struct stat before {};
  if (::fstat(fd, &before) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    return Status::IoError(path + ": cannot stat: " + why);
  }
  if (S_ISDIR(before.st_mode)) {
    ::close(fd);
    return Status::IoError(path + ": is a directory, not a file");
  }
  const std::string limit = std::to_string(max_bytes) + " bytes";
  const bool regular = S_ISREG(before.st_mode);
  if (regular && static_cast<std::size_t>(before.st_size) > max_bytes) {
    ::close(fd);
    return Status::IoError(path + ": " + std::to_string(before.st_size) +
                           " bytes is more than the limit of " + limit);
  }
  std::string text;
  if (regular) text.reserve(static_cast<std::size_t>(before.st_size));
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      return Status::IoError(path + ": read failed: " + why);
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      ::close(fd);
      return Status::IoError(path + ": more than the limit of " + limit +
                             (regular ? " (the file grew while being read)" : " (not a regular file)"));
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  struct stat after {};
  const bool stat_ok = ::fstat(fd, &after) == 0;
  ::close(fd);
  if (regular) {
    struct stat now {};
    const bool same_path = ::stat(path.c_str(), &now) == 0 && SameSnapshot(before, now);
    if (!stat_ok || !SameSnapshot(before, after) || !same_path ||
        text.size() != static_cast<std::size_t>(before.st_size)) {
      return Status::IoError(path + ": changed while being read (" +
                             std::to_string(before.st_size) + " bytes before, " +
                             std::to_string(text.size()) +
                             " read); read it again once it is complete");
    }
  }
  *content = std::move(text);
  return Status::Ok();
}

Status MakeDirectories(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) return Status::IoError("cannot create directory '" + path + "': " + ec.message());
  return Status::Ok();
}

}  // namespace tpfit
