// verify_accept_test.cpp - the verifier accepts CGAL's Delaunay triangulations, and the oracle
// itself follows dt3's conventions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "predicates/predicates.hpp"
#include "verify/verify_test_util.hpp"

namespace dt3::test {
namespace {

class AcceptsCgal : public ::testing::TestWithParam<Distribution> {};

TEST_P(AcceptsCgal, TwentyThousandPoints) {
  const Mesh mesh = cgal_mesh(GetParam(), 20000);
  ASSERT_GT(mesh.m(), 0u);
  const VerifyReport r = verify(mesh);
  EXPECT_TRUE(r.ok) << explain(r);
  EXPECT_TRUE(r.problems.empty());
  EXPECT_EQ(r.points, 20000u);
  EXPECT_EQ(r.tets, mesh.m());
  EXPECT_EQ(r.vertices_used, r.distinct_points);
  EXPECT_EQ(r.missing_points, 0u);
  EXPECT_EQ(r.non_delaunay_facets, 0u);
  EXPECT_EQ(r.euler_characteristic, 1);
  EXPECT_EQ(r.tets_covering_probe, 1u);
  EXPECT_EQ(2 * r.interior_facets + r.hull_facets, 4 * r.tets);
}

INSTANTIATE_TEST_SUITE_P(Distributions, AcceptsCgal,
                         ::testing::Values(Distribution::kUniform, Distribution::kGaussian,
                                           Distribution::kGrid, Distribution::kBall,
                                           Distribution::kSphere),
                         [](const auto& info) {
                           return std::string(distribution_name(info.param));
                         });

TEST(CgalOracle, TetsArePositiveInDt3Convention) {
  const double reference[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  EXPECT_EQ(orient3d(reference, reference + 3, reference + 6, reference + 9), Sign::kPositive);
  EXPECT_EQ(canonical_tets(cgal_delaunay(reference, 4)), (std::vector<std::uint32_t>{0, 1, 2, 3}));
  const Mesh mesh = cgal_mesh(Distribution::kUniform, 2000);
  for (std::size_t t = 0; t < mesh.m(); ++t) {
    const std::uint32_t* v = &mesh.tets[4 * t];
    ASSERT_EQ(orient3d(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3])),
              Sign::kPositive)
        << "tet " << t;
  }
}

TEST(CgalOracle, DuplicatesMapToTheLowestIndex) {
  Mesh mesh;
  mesh.xyz = generate_points(Distribution::kUniform, 500, 3);
  // Points 500..599 repeat 400..499, and point 0 is moved to repeat point 499 too, so the
  // lowest index of that group (0) is not the first one CGAL's spatial sort would meet.
  for (std::size_t i = 400; i < 500; ++i)
    mesh.xyz.insert(mesh.xyz.end(), &mesh.xyz[3 * i], &mesh.xyz[3 * i + 3]);
  std::copy(&mesh.xyz[3 * 499], &mesh.xyz[3 * 499 + 3], mesh.xyz.begin());
  mesh.tets = cgal_delaunay(mesh.xyz.data(), mesh.n());
  const std::set<std::uint32_t> used(mesh.tets.begin(), mesh.tets.end());
  EXPECT_TRUE(used.count(0));
  EXPECT_FALSE(used.count(499));
  EXPECT_EQ(*used.rbegin(), 498u);
  const VerifyReport r = verify(mesh);
  EXPECT_TRUE(r.ok) << explain(r);
  EXPECT_EQ(r.distinct_points, 499u);
  EXPECT_EQ(r.vertices_used, 499u);
}

TEST(CanonicalTets, KeepsOrientationAndOrder) {
  const std::vector<std::uint32_t> even = {5, 2, 9, 7, 9, 7, 5, 2, 2, 5, 7, 9};
  EXPECT_EQ(canonical_tets(even), (std::vector<std::uint32_t>{2, 5, 7, 9, 2, 5, 7, 9, 2, 5, 7, 9}));
  const std::vector<std::uint32_t> odd = {2, 5, 9, 7, 3, 1, 0, 4};
  EXPECT_EQ(canonical_tets(odd), (std::vector<std::uint32_t>{0, 1, 4, 3, 2, 5, 9, 7}));
}

TEST(VerifyAccepts, LatticeWithCosphericalFacets) {
  Mesh mesh;
  for (int x = 0; x < 6; ++x) {
    for (int y = 0; y < 6; ++y) {
      for (int z = 0; z < 6; ++z)
        mesh.xyz.insert(mesh.xyz.end(), {double(x), double(y), double(z)});
    }
  }
  mesh.tets = cgal_delaunay(mesh.xyz.data(), mesh.n());
  const VerifyReport r = verify(mesh);
  EXPECT_TRUE(r.ok) << explain(r);
  EXPECT_GT(r.cospherical_facets, 0u);
  EXPECT_GT(r.hull_coplanar_edges, 0u);
  EXPECT_EQ(r.distinct_points, 216u);
}

// Found by fuzz/fuzz_triangulate: coordinates one ulp apart (1e9 and its neighbouring doubles)
// leave no double strictly inside any tet, so the old probe (a rounded centroid) did not exist
// and every such mesh failed with "no probe point".
TEST(VerifyAccepts, LatticeOfAdjacentDoubles) {
  Mesh mesh;
  const double c[3] = {std::nextafter(1e9, 0.0), 1e9, std::nextafter(1e9, 2e9)};
  for (double x : c) {
    for (double y : c) {
      for (double z : c) mesh.xyz.insert(mesh.xyz.end(), {x, y, z});
    }
  }
  mesh.tets = cgal_delaunay(mesh.xyz.data(), mesh.n());
  ASSERT_EQ(mesh.m(), 48u);
  const VerifyReport r = verify(mesh);
  EXPECT_TRUE(r.ok) << explain(r);
  EXPECT_TRUE(r.probe_found);
  EXPECT_EQ(r.tets_covering_probe, 1u);
  EXPECT_EQ(r.hull_facets_not_facing_probe, 0u);
}

TEST(VerifyAccepts, SingleTetAndUnusedDuplicate) {
  Mesh mesh;
  mesh.xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0};  // point 4 repeats point 1
  mesh.tets = {0, 1, 2, 3};
  const VerifyReport r = verify(mesh);
  EXPECT_TRUE(r.ok) << explain(r);
  EXPECT_EQ(r.hull_facets, 4u);
  EXPECT_EQ(r.edges, 6u);
  EXPECT_EQ(r.distinct_points, 4u);
  EXPECT_EQ(r.euler_characteristic, 1);
}

TEST(VerifyAccepts, SameCountsOnAnyThreadCount) {
  Mesh mesh = cgal_mesh(Distribution::kGrid, 8000);
  std::swap(mesh.tets[40], mesh.tets[41]);  // some failures, so problems are compared too
  mesh.tets[4 * 77 + 2] = mesh.tets[4 * 500];
  VerifyReport one = verify(mesh, 1);
  VerifyReport three = verify(mesh, 3);
  one.seconds = three.seconds = 0;
  EXPECT_EQ(one.json(), three.json());
  EXPECT_FALSE(one.problems.empty());
}

}  // namespace
}  // namespace dt3::test
