#include "base/output_target.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "base/atomic_file.h"

namespace tpfit {
namespace {

namespace fs = std::filesystem;

std::string DirectoryOf(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

}  // namespace

bool SameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool same = fs::equivalent(a, b, ec);
    if (!ec) return same;
  }
  const fs::path ca = fs::weakly_canonical(a, ec);
  if (ec) return false;
  const fs::path cb = fs::weakly_canonical(b, ec);
  return !ec && ca == cb;
}

Status CheckOutputTarget(const std::string& path, const OutputTargetOptions& options) {
  if (Status s = CheckReplaceable(path); !s.ok()) return s;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && (st.st_mode & 0222) == 0 && !options.force) {
    return Status::IoError("'" + path +
                           "' is read-only; it is not replaced unless --force is given");
  }
  const std::string dir = DirectoryOf(path);
  // Creating a file is the only reliable test (root ignores modes, and a
  // read-only mount shows only on a write).
  const std::string probe = path + ".tpfit-probe." + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    return Status::IoError("cannot write '" + path + "': " + std::strerror(errno));
  }
  ::close(fd);
  ::unlink(probe.c_str());
  RemoveStaleTemporaries(path);
  struct statvfs fs_info {};
  if (::statvfs(dir.c_str(), &fs_info) == 0 && fs_info.f_bavail == 0) {
    return Status::IoError("cannot write '" + path + "': " + std::strerror(ENOSPC));
  }
  return Status::Ok();
}

}  // namespace tpfit
