// What an output may replace, and what is left behind (issue 16, items
// 6-8): only regular files are replaced, a read-only one only with force,
// the same file under another spelling is recognised, and temporaries of
// killed runs do not pile up.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "base/atomic_file.h"
#include "base/output_target.h"

namespace tpfit {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() / ("tpfit_outsafe_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The pid of a process that has exited and been reaped.
pid_t DeadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

TEST(OutputSafety, TemporariesOfDeadProcessesAreRemovedOthersKept) {
  const fs::path dir = FreshDir("stale");
  const fs::path out = dir / "out.nc";
  const fs::path stale = dir / ("out.nc.tmp." + std::to_string(DeadPid()) + ".0");
  const fs::path live = dir / ("out.nc.tmp." + std::to_string(::getppid()) + ".3");
  const fs::path other_name = dir / "other.nc.tmp.1.0";
  const fs::path not_ours = dir / "out.nc.tmp.notes";
  const fs::path no_pid = dir / "out.nc.tmp.99999999999999999999999.0";
  for (const fs::path& p : {stale, live, other_name, not_ours, no_pid}) std::ofstream(p) << "x";
  ASSERT_TRUE(CheckOutputTarget(out.string(), OutputTargetOptions()).ok());
  ASSERT_TRUE(WriteFileAtomically(out.string(), "new").ok());
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other_name));
  EXPECT_TRUE(fs::exists(not_ours));
  EXPECT_TRUE(fs::exists(no_pid));
  EXPECT_EQ(Slurp(out), "new");
  fs::remove_all(dir);
}

TEST(OutputSafety, OnlyRegularFilesAreReplaced) {
  const fs::path dir = FreshDir("kinds");
  const fs::path target = dir / "precious.txt";
  std::ofstream(target) << "precious";
  const fs::path link = dir / "link.nc";
  fs::create_symlink(target, link);
  const fs::path fifo = dir / "fifo.nc";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const fs::path subdir = dir / "subdir.nc";
  fs::create_directories(subdir);
  const struct {
    fs::path path;
    const char* kind;
  } cases[] = {{link, "a symbolic link"}, {fifo, "a FIFO"}, {subdir, "a directory"},
               {"/dev/null", "a device node"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.path.string());
    const Status check = CheckOutputTarget(c.path.string(), OutputTargetOptions());
    EXPECT_EQ(check.code(), StatusCode::kIoError);
    EXPECT_NE(check.message().find(c.kind), std::string::npos) << check.message();
    if (c.path == "/dev/null") continue;  // never try to replace the real one
    const Status write = WriteFileAtomically(c.path.string(), "output");
    EXPECT_EQ(write.code(), StatusCode::kIoError);
  }
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(Slurp(target), "precious");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // Nothing but what the test made is left.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), {}), 4);
  fs::remove_all(dir);
}

TEST(OutputSafety, ReadOnlyTargetIsReplacedOnlyWithForce) {
  const fs::path dir = FreshDir("readonly");
  const fs::path out = dir / "out.nc";
  std::ofstream(out) << "old";
  fs::permissions(out, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  const Status refused = CheckOutputTarget(out.string(), OutputTargetOptions());
  EXPECT_EQ(refused.code(), StatusCode::kIoError);
  EXPECT_NE(refused.message().find("read-only"), std::string::npos) << refused.message();
  OutputTargetOptions force;
  force.force = true;
  EXPECT_TRUE(CheckOutputTarget(out.string(), force).ok());
  EXPECT_TRUE(CheckOutputTarget((dir / "new.nc").string(), OutputTargetOptions()).ok());
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), {}), 1) << "the probe file was left";
  fs::remove_all(dir);
}

TEST(OutputSafety, MissingDirectoryIsRefusedWithTheCause) {
  const Status s = CheckOutputTarget("/nonexistent-dir/x/out.nc", OutputTargetOptions());
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_EQ(s.message(), "cannot write '/nonexistent-dir/x/out.nc': No such file or directory");
}

TEST(OutputSafety, SameFileSeesThroughSpellingsAndLinks) {
  const fs::path dir = FreshDir("same");
  fs::create_directories(dir / "faults");
  const fs::path input = dir / "faults" / "s6.ngc";
  std::ofstream(input) << "G0 X0\n";
  fs::create_symlink(input, dir / "alias.ngc");
  fs::create_hard_link(input, dir / "hard.ngc");
  for (const fs::path& spelling :
       {dir / "faults" / "." / "s6.ngc", dir / "faults" / ".." / "faults" / "s6.ngc",
        dir / "alias.ngc", dir / "hard.ngc"}) {
    EXPECT_TRUE(SameFile(spelling.string(), input.string())) << spelling;
  }
  EXPECT_FALSE(SameFile((dir / "faults" / "s7.ngc").string(), input.string()));
  EXPECT_FALSE(SameFile((dir / "other.ngc").string(), input.string()));
  fs::remove_all(dir);
}

TEST(OutputSafety, ReadFileRefusesMoreThanTheLimit) {
  const fs::path dir = FreshDir("limit");
  std::ofstream(dir / "big.nc") << std::string(2000, 'x');
  std::string content;
  const Status s = ReadFile((dir / "big.nc").string(), &content, 1000);
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_NE(s.message().find("2000 bytes is more than the limit of 1000 bytes"),
            std::string::npos)
      << s.message();
  EXPECT_TRUE(ReadFile((dir / "big.nc").string(), &content, 2000).ok());
  EXPECT_EQ(content.size(), 2000u);
  fs::remove_all(dir);
}

// A torn read (a file rewritten while it is read) shows as a byte count
// that disagrees with the size the file had. /proc files report size 0 but
// have content: the same disagreement, made deterministic.
TEST(OutputSafety, ReadFileRefusesBytesThatDisagreeWithTheFilesSize) {
  std::string content = "untouched";
  const Status s = ReadFile("/proc/self/status", &content);
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_NE(s.message().find("changed while being read (0 bytes before"), std::string::npos)
      << s.message();
  EXPECT_TRUE(content.empty());
}

}  // namespace
}  // namespace tpfit
