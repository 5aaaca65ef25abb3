// test_counts.cpp - PredicateCounts: per stage, summed over running and exited threads,
// and reset.
#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "gen.hpp"
#include "predicates/predicates.hpp"

namespace dt3::test {
namespace {

std::uint64_t orient_total(const PredicateCounts& k) {
  return k.orient_static + k.orient_semistatic + k.orient_exact;
}

void random_orients(int n, std::uint64_t seed) {
  Gen g(seed);
  for (int i = 0; i < n; ++i) {
    Tuple t = g.random_tuple();
    orient3d(t.p[0].data(), t.p[1].data(), t.p[2].data(), t.p[3].data());
  }
}

TEST(PredicateCounts, EachStageIsCounted) {
  reset_predicate_counts();
  const double o[3] = {0, 0, 0}, x[3] = {1, 0, 0}, y[3] = {0, 1, 0}, z[3] = {0, 0, 1};
  const double xy[3] = {1, 1, 0}, xyz[3] = {1, 1, 1}, in[3] = {0.25, 0.25, 0.25};
  EXPECT_EQ(orient3d(o, x, y, z), Sign::kPositive);   // semi-static
  EXPECT_EQ(orient3d(o, x, y, xy), Sign::kZero);      // exact
  EXPECT_EQ(insphere_exact(o, x, y, z, in), Sign::kPositive);  // semi-static
  // Cube corners: exact zero, then perturbed. (1,1,1) is the lexicographically largest point:
  // as e it is outside at once; as d, orient3d(o,x,y,e) decides (one more orient3d call).
  EXPECT_EQ(insphere(o, x, y, z, xyz), Sign::kNegative);
  EXPECT_EQ(insphere(o, x, y, xyz, z), Sign::kPositive);
  const double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
  Predicates pred(lo, hi);
  EXPECT_EQ(pred.orient3d(o, x, y, z), Sign::kPositive);       // static
  EXPECT_EQ(pred.insphere_exact(o, x, y, z, in), Sign::kPositive);
  PredicateCounts k = predicate_counts();
  EXPECT_EQ(k.orient_static, 1u);
  EXPECT_EQ(k.insphere_static, 1u);
  EXPECT_EQ(k.insphere_semistatic, 1u);
  EXPECT_EQ(k.insphere_exact, 2u);
  EXPECT_EQ(k.insphere_perturbed, 2u);
  EXPECT_EQ(k.orient_semistatic, 2u);  // one direct, one made by the perturbation
  EXPECT_EQ(k.orient_exact, 1u);
}

// The tallied calls leave the static filter's decisions in the tally until count_static(),
// and count the other stages at once, as the plain calls do.
TEST(PredicateCounts, TalliedStaticDecisionsWaitForCountStatic) {
  const double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
  Predicates pred(lo, hi);
  const double o[3] = {0, 0, 0}, x[3] = {1, 0, 0}, y[3] = {0, 1, 0}, z[3] = {0, 0, 1};
  const double in[3] = {0.25, 0.25, 0.25}, out[3] = {2, 2, 2}, xyz[3] = {1, 1, 1};
  reset_predicate_counts();
  Predicates::Tally tally;
  EXPECT_EQ(pred.orient3d(o, x, y, z, tally), Sign::kPositive);
  EXPECT_EQ(pred.insphere(o, x, y, z, in, tally), Sign::kPositive);
  const double* t0[4] = {o, x, y, z};
  const double* t1[4] = {o, x, y, z};
  Sign two[2];
  pred.insphere_pair(t0, t1, out, two, tally);
  EXPECT_EQ(two[0], Sign::kNegative);
  EXPECT_EQ(two[1], Sign::kNegative);
  EXPECT_EQ(pred.insphere(o, x, y, z, xyz, tally), Sign::kNegative);  // exact zero, perturbed
  EXPECT_EQ(tally.orient, 1u);
  EXPECT_EQ(tally.insphere, 3u);
  PredicateCounts k = predicate_counts();
  EXPECT_EQ(k.orient_static, 0u);
  EXPECT_EQ(k.insphere_static, 0u);
  EXPECT_EQ(k.insphere_exact, 1u);
  EXPECT_EQ(k.insphere_perturbed, 1u);
  Predicates::count_static(tally);
  k = predicate_counts();
  EXPECT_EQ(k.orient_static, 1u);
  EXPECT_EQ(k.insphere_static, 3u);
}

TEST(PredicateCounts, SumsOverExitedThreads) {
  reset_predicate_counts();
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) threads.emplace_back(random_orients, 1000, 500 + i);
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(orient_total(predicate_counts()), 4000u);
  random_orients(10, 1);
  EXPECT_EQ(orient_total(predicate_counts()), 4010u);
}

TEST(PredicateCounts, SumsOverRunningThreadsOnce) {
  reset_predicate_counts();
  std::mutex m;
  std::condition_variable cv;
  bool counted = false, release = false;
  std::thread worker([&] {
    random_orients(700, 7);
    std::unique_lock<std::mutex> lock(m);
    counted = true;
    cv.notify_all();
    cv.wait(lock, [&] { return release; });
  });
  {
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return counted; });
  }
  EXPECT_EQ(orient_total(predicate_counts()), 700u);  // alive: read from its block
  {
    std::lock_guard<std::mutex> lock(m);
    release = true;
  }
  cv.notify_all();
  worker.join();
  EXPECT_EQ(orient_total(predicate_counts()), 700u);  // exited: folded in, not twice
}

TEST(PredicateCounts, SumsOverOpenMPThreads) {
  reset_predicate_counts();
  const int kTasks = 64;
#pragma omp parallel for schedule(dynamic)
  for (int i = 0; i < kTasks; ++i) random_orients(50, 900 + i);
  EXPECT_EQ(orient_total(predicate_counts()), std::uint64_t(kTasks) * 50);
}

TEST(PredicateCounts, ResetZeroesLiveAndRetired) {
  std::thread([] { random_orients(100, 3); }).join();
  random_orients(100, 4);
  EXPECT_GE(orient_total(predicate_counts()), 200u);
  reset_predicate_counts();
  PredicateCounts k = predicate_counts();
  EXPECT_EQ(orient_total(k), 0u);
  EXPECT_EQ(k.insphere_static + k.insphere_semistatic + k.insphere_exact + k.insphere_perturbed, 0u);
  random_orients(5, 5);
  EXPECT_EQ(orient_total(predicate_counts()), 5u);
}

}  // namespace
}  // namespace dt3::test
