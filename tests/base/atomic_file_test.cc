#include "base/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <string>

namespace tpfit {
namespace {

std::string TempDir() {
  std::string dir = std::filesystem::temp_directory_path() /
                    ("tpfit_atomic_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(AtomicFile, WritesAndReplacesWholeFiles) {
  const std::string path = TempDir() + "/a.txt";
  ASSERT_TRUE(WriteFileAtomically(path, "old").ok());
  ASSERT_TRUE(WriteFileAtomically(path, "new content").ok());
  std::string content;
  ASSERT_TRUE(ReadFile(path, &content).ok());
  EXPECT_EQ(content, "new content");
}

TEST(AtomicFile, UncommittedFileLeavesNoTraceAndKeepsTheOldOne) {
  const std::string dir = TempDir() + "/uncommitted";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/b.txt";
  ASSERT_TRUE(WriteFileAtomically(path, "old").ok());
  {
    AtomicOutputFile f(path);
    f.stream() << "half";
  }
  std::string content;
  ASSERT_TRUE(ReadFile(path, &content).ok());
  EXPECT_EQ(content, "old");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
}

// A child killed in the middle of a large write leaves either the old file or
// the complete new one, never a prefix.
TEST(AtomicFile, KilledWriterLeavesOldOrNewFile) {
  const std::string path = TempDir() + "/killed.txt";
  const std::string big(8 << 20, 'x');
  for (int attempt = 0; attempt < 5; ++attempt) {
    ASSERT_TRUE(WriteFileAtomically(path, "old").ok());
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      for (;;) {
        if (!WriteFileAtomically(path, big).ok()) ::_exit(1);
      }
    }
    ::usleep(20000 * (attempt + 1));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    std::string content;
    ASSERT_TRUE(ReadFile(path, &content).ok());
    EXPECT_TRUE(content == "old" || content == big) << "size " << content.size();
  }
}

TEST(AtomicFile, UnwritableDirectoryIsAnIoError) {
  const Status s = WriteFileAtomically("/nonexistent-dir/x/y.txt", "z");
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_NE(s.message().find("/nonexistent-dir/x/y.txt"), std::string::npos);
}

TEST(AtomicFile, MissingFileNamesThePath) {
  std::string content;
  const Status s = ReadFile("/no/such/file.nc", &content);
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_NE(s.message().find("/no/such/file.nc"), std::string::npos);
}

}  // namespace
}  // namespace tpfit
