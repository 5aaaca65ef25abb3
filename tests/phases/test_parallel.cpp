// test_parallel.cpp - the parallel phases (insertion, flipping, repair, the cavity kernel,
// verifier) on several thread counts; small enough to run under ThreadSanitizer (scripts/tsan.sh).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>

#include "dt3/generate.hpp"
#include "dt3/triangulate.hpp"
#include "dt3/verify.hpp"
#include "support/mesh_links.hpp"
#include "support/test_scale.hpp"

namespace dt3 {
namespace {

// Tets as sorted vertex quadruples, sorted: a canonical form of the tet set.
std::vector<std::uint32_t> tet_set(const Triangulation& tri) {
  std::vector<std::array<std::uint32_t, 4>> q(tri.size());
  for (std::size_t t = 0; t < tri.size(); ++t) {
    std::copy_n(&tri.tets[4 * t], 4, q[t].begin());
    std::sort(q[t].begin(), q[t].end());
  }
  std::sort(q.begin(), q.end());
  std::vector<std::uint32_t> out;
  for (auto& a : q) out.insert(out.end(), a.begin(), a.end());
  return out;
}

// Both kernels on 1-4 threads: every result verifies, its links match its tets (the output
// moves its chunks of slots on every thread, packing the links down over records that earlier
// chunks may still be reading), and all are the same set of tets.
void check_threads(Distribution d, std::size_t n) {
  std::vector<double> xyz = generate_points(d, n, 21);
  std::vector<std::uint32_t> reference;
  for (Kernel kernel : {Kernel::kFlip, Kernel::kCavity})
    for (int threads : {1, 2, 3, 4}) {
      const char* kname = kernel == Kernel::kFlip ? "flip" : "cavity";
      Options opt;
      opt.threads = threads;
      opt.kernel = kernel;
      Triangulation tri = triangulate(xyz.data(), xyz.size() / 3, opt);
      VerifyOptions vo;
      vo.threads = threads;
      VerifyReport rep = verify_delaunay(xyz.data(), xyz.size() / 3, tri.tets.data(), tri.size(), vo);
      ASSERT_TRUE(rep.ok) << distribution_name(d) << " " << kname << " threads " << threads << ": "
                          << rep.summary();
      test::expect_links_match_tets(tri, std::string(distribution_name(d)) + " " + kname + " threads " +
                                       std::to_string(threads));
      if (reference.empty())
        reference = tet_set(tri);
      else
        ASSERT_EQ(tet_set(tri), reference) << distribution_name(d) << " " << kname << " threads " << threads;
    }
}

TEST(Parallel, UniformSameTetsForEveryThreadCount) {
  check_threads(Distribution::kUniform, test::scaled(20000));
}
TEST(Parallel, GridSameTetsForEveryThreadCount) {
  check_threads(Distribution::kGrid, test::scaled(20000));
}
TEST(Parallel, SphereSameTetsForEveryThreadCount) {
  check_threads(Distribution::kSphere, test::scaled(10000));
}
TEST(Parallel, LatticeSameTetsForEveryThreadCount) { check_threads(Distribution::kLattice, 2744); }

// The last batch in two steps with new ranges for the second (from kTwoStepRun = 32768
// points a run on: at 100K points the last batch has 87K, so 2 threads take it; 3 do not):
// the same tets as one thread.
void check_two_steps(Distribution d) {
  std::vector<double> xyz = generate_points(d, 100000, 8);
  std::vector<std::uint32_t> reference;
  for (int threads : {1, 2}) {
    Options opt;
    opt.threads = threads;
    Triangulation tri = triangulate(xyz.data(), xyz.size() / 3, opt);
    test::expect_links_match_tets(tri, std::string(distribution_name(d)) + " threads " + std::to_string(threads));
    if (threads == 2)  // the slabs across the runs' borders left points to slabs across theirs
      EXPECT_GT(tri.stats.cavity_slab_again, 0u) << distribution_name(d);
    if (reference.empty()) {
      VerifyReport rep = verify_delaunay(xyz.data(), xyz.size() / 3, tri.tets.data(), tri.size());
      ASSERT_TRUE(rep.ok) << distribution_name(d) << ": " << rep.summary();
      reference = tet_set(tri);
    } else {
      ASSERT_EQ(tet_set(tri), reference) << distribution_name(d) << " threads " << threads;
    }
  }
}
TEST(Parallel, LastBatchInTwoStepsUniform) { check_two_steps(Distribution::kUniform); }
TEST(Parallel, LastBatchInTwoStepsGrid) { check_two_steps(Distribution::kGrid); }

}  // namespace
}  // namespace dt3

namespace dt3 {
namespace {

// The insertion rule changes the route, never the result (the perturbed Delaunay
// triangulation is unique).
TEST(Parallel, InsertionRuleDoesNotChangeTheTets) {
  std::vector<double> xyz = generate_points(Distribution::kGrid, 8000, 5);
  Options a, b;
  a.kernel = b.kernel = Kernel::kFlip;
  b.rule = InsertionRule::kFirst;
  Triangulation ta = triangulate(xyz.data(), xyz.size() / 3, a);
  Triangulation tb = triangulate(xyz.data(), xyz.size() / 3, b);
  EXPECT_NE(ta.stats.flips23, tb.stats.flips23);  // a different route was taken
  EXPECT_EQ(tet_set(ta), tet_set(tb));
}

}  // namespace
}  // namespace dt3
