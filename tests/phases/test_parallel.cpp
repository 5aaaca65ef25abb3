// test_parallel.cpp - the parallel phases (insertion, flipping, repair, the cavity kernel,
// verifier) on several thread counts; small enough to run under ThreadSanitizer (scripts/tsan.sh).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>

#include "dt3/generate.hpp"
#include "dt3/triangulate.hpp"
#include "dt3/verify.hpp"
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

// The output's links: neighbour i of t holds t's facet opposite vertex i and links back to t;
// -1 on the hull, whose facets are even in number (a closed triangulated surface). The
// output moves its chunks of slots on every thread, packing the links down over records
// that earlier chunks may still be reading.
void expect_links_match_tets(const Triangulation& tri, const std::string& what) {
  const std::size_t m = tri.size();
  std::size_t hull = 0;
  for (std::size_t t = 0; t < m; ++t)
    for (int i = 0; i < 4; ++i) {
      const std::int32_t u = tri.neighbors[4 * t + i];
      if (u < 0) {
        ++hull;
        continue;
      }
      ASSERT_LT(static_cast<std::size_t>(u), m) << what;
      int back = -1, shared = 0;
      for (int j = 0; j < 4; ++j) {
        if (tri.neighbors[4 * std::size_t(u) + j] == std::int32_t(t)) back = j;
        for (int k = 0; k < 4; ++k) shared += k != i && tri.tets[4 * t + k] == tri.tets[4 * std::size_t(u) + j];
      }
      ASSERT_GE(back, 0) << what << ": tet " << t << " neighbour " << i;
      ASSERT_EQ(shared, 3) << what << ": tet " << t << " neighbour " << i;
    }
  EXPECT_GT(hull, 0u) << what;
  EXPECT_EQ(hull % 2, 0u) << what;  // a closed triangulated surface has an even number of facets
}

// Both kernels on 1-4 threads: every result verifies, its links match its tets, and all are
// the same set of tets.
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
      expect_links_match_tets(tri, std::string(distribution_name(d)) + " " + kname + " threads " +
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
