// The kept helper threads (common/helper_threads.h): a task that hands out its own work is
// finished exactly once whoever joins in, and a second caller meanwhile runs its task alone.
#include "common/helper_threads.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

namespace cgw {
namespace {

TEST(HelperThreads, EveryItemIsDoneOnceAndTheCallReturnsOnlyAfterIt) {
  for (int helpers : {0, 1, 3}) {
    for (int round = 0; round < 50; ++round) {
      constexpr int kItems = 200;
      std::vector<std::atomic<int>> done(kItems);
      std::atomic<int> next{0};
      run_with_helpers(helpers, [&] {
        for (int k = next++; k < kItems; k = next++) ++done[static_cast<std::size_t>(k)];
      });
      for (const std::atomic<int>& d : done) ASSERT_EQ(d.load(), 1) << helpers;
    }
  }
}

TEST(HelperThreads, ACallerWhileTheHelpersAreLentRunsItsTaskAlone) {
  std::atomic<bool> inner_done{false};
  run_with_helpers(1, [&] {
    if (inner_done.exchange(true)) return;  // the helper, if it wakes in time, does nothing
    std::jthread other([&] {
      int calls = 0;
      run_with_helpers(1, [&] { ++calls; });
      EXPECT_EQ(calls, 1);
    });
  });
  EXPECT_TRUE(inner_done.load());
}

}  // namespace
}  // namespace cgw
