// Tests of the runtime seam: an exception thrown on a worker thread (as an allocation failure
// would be) reaches the caller instead of terminating the process.
#include <gtest/gtest.h>

#include <atomic>
#include <new>
#include <stdexcept>

#include "parallel/parallel.hpp"

namespace dt3 {
namespace {

TEST(Runtime, BadAllocOnAWorkerReachesTheCaller) {
  Runtime rt{2};
  std::atomic<int> done{0};
  EXPECT_THROW(parallel_for(rt, 100000,
                            [&](std::size_t i) {
                              if (i == 99999) throw std::bad_alloc();
                              done.fetch_add(1, std::memory_order_relaxed);
                            }),
               std::bad_alloc);
  EXPECT_EQ(done.load(), 99999);  // the other iterations still ran
}

TEST(Runtime, FirstExceptionOfTasksIsKept) {
  Runtime rt{2};
  EXPECT_THROW(parallel_tasks(rt, 2, [](int k) {
                 if (k == 1) throw std::runtime_error("task 1");
               }),
               std::runtime_error);
}

TEST(Runtime, NoExceptionRunsEveryIteration) {
  Runtime rt{2};
  std::atomic<long> sum{0};
  parallel_for(rt, 5000, [&](std::size_t i) { sum.fetch_add(long(i), std::memory_order_relaxed); });
  EXPECT_EQ(sum.load(), 5000L * 4999 / 2);
}

}  // namespace
}  // namespace dt3
