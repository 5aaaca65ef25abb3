// test_triangulate_slow.cpp - 1,000,000 points of each paper distribution, both kernels,
// verified (label slow).
#include <gtest/gtest.h>

#include <cstdio>

#include "dt3/generate.hpp"
#include "dt3/triangulate.hpp"
#include "dt3/verify.hpp"

namespace dt3 {
namespace {

TEST(Slow, MillionPointsEachDistribution) {
  for (Distribution d : {Distribution::kUniform, Distribution::kGaussian, Distribution::kGrid,
                         Distribution::kBall, Distribution::kSphere}) {
    std::vector<double> xyz = generate_points(d, 1000000, 1);
    for (Kernel k : {Kernel::kCavity, Kernel::kFlip}) {
      Options opt;
      opt.kernel = k;
      Triangulation tri = triangulate(xyz.data(), xyz.size() / 3, opt);
      VerifyReport rep = verify_delaunay(xyz.data(), xyz.size() / 3, tri.tets.data(), tri.size());
      EXPECT_TRUE(rep.ok) << rep.summary();
      std::printf("%s, %s kernel: %.2f s, %zu tets\n", distribution_name(d),
                  k == Kernel::kFlip ? "flip" : "cavity", tri.stats.seconds_total, tri.size());
    }
  }
}

}  // namespace
}  // namespace dt3
