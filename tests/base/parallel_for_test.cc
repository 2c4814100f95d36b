#include "base/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

namespace tpfit {
namespace {

TEST(ParallelFor, EveryIndexRunsExactlyOnceForAnyThreadCount) {
  for (int threads : {0, 1, 2, 3, 8}) {
    for (std::size_t count : {0u, 1u, 2u, 7u, 1000u}) {
      std::vector<std::atomic<int>> hits(count);
      ParallelFor(count, threads, [&](std::size_t i) { hits[i].fetch_add(1); });
      for (std::size_t i = 0; i < count; ++i) {
        EXPECT_EQ(hits[i].load(), 1) << "threads " << threads << " count " << count << " i " << i;
      }
    }
  }
}

TEST(ParallelFor, UsesAtMostTheRequestedWorkersAndRunsInlineForOne) {
  std::mutex m;
  std::set<std::thread::id> ids;
  // Items that take a moment, so a second worker gets some of them.
  ParallelFor(64, 2, [&](std::size_t) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::lock_guard<std::mutex> lock(m);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_LE(ids.size(), 2u);
  EXPECT_EQ(ids.count(std::this_thread::get_id()), 0u);  // workers, not the caller
  ids.clear();
  ParallelFor(5, 1, [&](std::size_t) { ids.insert(std::this_thread::get_id()); });
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(*ids.begin(), std::this_thread::get_id());  // one thread: inline
}

}  // namespace
}  // namespace tpfit
