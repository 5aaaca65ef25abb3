// Tests of the runtime seam: an exception thrown on a worker thread (as an allocation failure
// would be) reaches the caller instead of terminating the process; parallel_two_steps keeps
// each task on its thread and runs between() alone, once, in between.
#include <gtest/gtest.h>

#include <atomic>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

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

// Records what ran where, in which order, for parallel_two_steps.
struct TwoStepLog {
  std::vector<std::thread::id> first_on = std::vector<std::thread::id>(3), second_on = std::vector<std::thread::id>(3);
  std::atomic<int> firsts{0}, seconds{0}, betweens{0};
  int firsts_seen_between = -1, seconds_seen_between = -1;
  std::vector<std::string> order;  // only when the steps run on one thread
};

void run_two_steps(const Runtime& rt, TwoStepLog& log, bool record_order) {
  parallel_two_steps(
      rt, 3,
      [&](int k) {
        log.first_on[k] = std::this_thread::get_id();
        if (record_order) log.order.push_back("first " + std::to_string(k));
        log.firsts.fetch_add(1);
      },
      [&] {
        log.firsts_seen_between = log.firsts.load(), log.seconds_seen_between = log.seconds.load();
        if (record_order) log.order.push_back("between");
        log.betweens.fetch_add(1);
      },
      [&](int k) {
        log.second_on[k] = std::this_thread::get_id();
        if (record_order) log.order.push_back("second " + std::to_string(k));
        log.seconds.fetch_add(1);
      });
}

TEST(Runtime, TwoStepsKeepEachTaskOnItsThread) {
  TwoStepLog log;
  run_two_steps(Runtime{3}, log, false);
  EXPECT_EQ(log.betweens.load(), 1);
  EXPECT_EQ(log.firsts_seen_between, 3);  // every first step done, no second begun
  EXPECT_EQ(log.seconds_seen_between, 0);
  EXPECT_EQ(log.seconds.load(), 3);
  EXPECT_EQ(log.first_on, log.second_on);
  EXPECT_NE(log.first_on[0], log.first_on[1]);  // three threads, one task each
  EXPECT_NE(log.first_on[1], log.first_on[2]);
}

// Inside another parallel region the team is one thread: all of it runs there, in order.
TEST(Runtime, TwoStepsInANestedRegionRunInOrderOnOneThread) {
  TwoStepLog log;
#pragma omp parallel num_threads(2)
  {
#pragma omp single
    run_two_steps(Runtime{3}, log, true);
  }
  EXPECT_EQ(log.order, (std::vector<std::string>{"first 0", "first 1", "first 2", "between", "second 0",
                                                 "second 1", "second 2"}));
}

TEST(Runtime, TwoStepsStopAfterAStepThatThrew) {
  std::atomic<int> after{0};
  EXPECT_THROW(parallel_two_steps(
                   Runtime{2}, 2,
                   [](int k) {
                     if (k == 1) throw std::runtime_error("first 1");
                   },
                   [&] { after.fetch_add(1); }, [&](int) { after.fetch_add(1); }),
               std::runtime_error);
  EXPECT_EQ(after.load(), 0);
}

}  // namespace
}  // namespace dt3
