// Killing `tpfit fit` at any moment leaves the -o file either as it was
// before (here: absent, or an older complete output) or complete, never
// half written, and leaves no temporary file in place of it.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <string>
#include <thread>

#include "tests/reliability/fit_output_support.h"

namespace tpfit {
namespace {

namespace fs = std::filesystem;

constexpr double kToleranceMm = 0.01;
constexpr int kKills = 12;

TEST(AtomicOutput, KilledRunLeavesOldOrCompleteFileNeverPartial) {
  const fs::path dir = testing::FreshTempDir("atomic");
  const fs::path input = fs::path(TPFIT_DATA_DIR) / "gcode" / "camotics_botomata_pocket_arcs.nc";
  const fs::path out = dir / "out.nc";
  // The complete output, and how long a whole run takes.
  const auto t0 = std::chrono::steady_clock::now();
  const testing::ChildResult full = testing::FitWithBinary(input, kToleranceMm, dir / "ref.nc");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(full.exit_code, 0) << full.output;
  const std::string complete = testing::ReadWholeFile(dir / "ref.nc");
  const std::string old = "(an older output)\nM30\n";

  std::mt19937 random(12345);
  std::uniform_real_distribution<double> when(0.0, 1.1 * seconds);
  int completed = 0, killed = 0;
  for (int i = 0; i < kKills; ++i) {
    const bool had_old = i % 2 == 1;
    fs::remove(out);
    if (had_old) testing::WriteWholeFile(out, old);
    const pid_t pid = testing::SpawnTpfit({"fit", input.string(), "--tolerance", "0.01", "-o",
                                           out.string()});
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(when(random)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    (WIFSIGNALED(status) ? killed : completed)++;
    if (fs::exists(out)) {
      const std::string now = testing::ReadWholeFile(out);
      EXPECT_TRUE(now == complete || (had_old && now == old))
          << "kill " << i << ": partial file of " << now.size() << " bytes (complete "
          << complete.size() << ")";
    } else {
      EXPECT_FALSE(had_old) << "kill " << i << ": the old output vanished";
    }
  }
  // Temporary files of killed runs may stay (named apart), but never as -o.
  std::size_t stray_named_out = 0;
  for (const auto& e : fs::directory_iterator(dir)) stray_named_out += e.path() == out;
  EXPECT_LE(stray_named_out, 1u);
  EXPECT_GT(killed, 0) << "no run was interrupted; the test proves nothing";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tpfit
