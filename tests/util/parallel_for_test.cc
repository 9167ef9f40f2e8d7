#include "libmatch/util/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

TEST(ParallelFor, RunsEveryTaskOnceForAnyThreadCount) {
  for (int threads : {0, 1, 2, 5, 64}) {
    std::vector<std::atomic<int>> runs(100);
    ParallelFor(100, threads, [&](int i) { ++runs[i]; });
    for (int i = 0; i < 100; ++i)
      EXPECT_EQ(runs[i], 1) << "task " << i << ", " << threads << " threads";
  }
  ParallelFor(0, 3, [](int) { FAIL() << "no task expected"; });
}

TEST(ParallelFor, RethrowsATaskExceptionInTheCaller) {
  for (int threads : {1, 3}) {
    std::atomic<int> started{0};
    EXPECT_THROW(ParallelFor(1000, threads,
                             [&](int i) {
                               ++started;
                               if (i == 10) throw std::runtime_error("task 10");
                             }),
                 std::runtime_error);
    if (threads == 1) {
      EXPECT_EQ(started, 11) << "the remaining tasks are skipped";
    }
  }
}

TEST(ParallelFor, ZeroMeansAllCoresAndNegativeIsAnError) {
  EXPECT_EQ(ResolveThreads(3), 3);
  EXPECT_EQ(ResolveThreads(0), static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  EXPECT_THROW(ResolveThreads(-1), InputError);
}

}  // namespace
}  // namespace libmatch
