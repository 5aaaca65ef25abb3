// test_bad_input.cpp - triangulate() on every kind of bad or extreme point set: each invalid
// case gets its documented ErrorCode and a one-line message naming the problem; each valid
// extreme case triangulates and passes the independent verifier.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "dt3/error.hpp"
#include "dt3/generate.hpp"
#include "dt3/triangulate.hpp"
#include "dt3/verify.hpp"
#include "phases/state.hpp"
#include "support/expect_error.hpp"

namespace dt3 {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Eight points in general position (a perturbed cube).
std::vector<double> cube() {
  return {0, 0, 0, 1, 0, 0.1, 0, 1, 0.2, 1, 1, 0.3, 0.1, 0, 1, 1, 0.2, 1, 0, 1, 1.1, 1, 1, 1.2};
}

using test::expect_refused;

void expect_refused_points(const std::vector<double>& xyz, ErrorCode code,
                           std::initializer_list<std::string> needles, const Options& opt = {}) {
  expect_refused([&] { triangulate(xyz.data(), xyz.size() / 3, opt); }, code, needles);
}

// Triangulates, verifies exactly, and checks vertex_map: every point maps to the lowest input
// index with the same coordinates, and only such representatives appear in tets.
Triangulation expect_valid(const std::vector<double>& xyz, const Options& opt = {}) {
  const std::size_t n = xyz.size() / 3;
  Triangulation tri = triangulate(xyz.data(), n, opt);
  VerifyReport rep = verify_delaunay(xyz.data(), n, tri.tets.data(), tri.size());
  EXPECT_TRUE(rep.ok) << rep.summary();
  EXPECT_EQ(tri.vertex_map.size(), n);
  std::size_t merged = 0;
  for (std::size_t i = 0; i < n && i < tri.vertex_map.size(); ++i) {
    std::uint32_t r = tri.vertex_map[i];
    EXPECT_LE(r, i);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(xyz[3 * r + k], xyz[3 * i + k]) << "point " << i;
    merged += r != i;
  }
  EXPECT_EQ(tri.duplicates, merged);
  for (std::uint32_t v : tri.tets) EXPECT_EQ(tri.vertex_map[v], v);
  return tri;
}

TEST(BadInput, EmptyInputIsDegenerate) {
  expect_refused([] { triangulate(nullptr, 0); }, ErrorCode::kDegenerate, {"0 points"});
}

TEST(BadInput, OnePointIsDegenerate) {
  expect_refused_points({1, 2, 3}, ErrorCode::kDegenerate, {"1 points", "at least 4"});
}

TEST(BadInput, TwoPointsAreDegenerate) {
  expect_refused_points({0, 0, 0, 1, 1, 1}, ErrorCode::kDegenerate, {"2 points", "at least 4"});
}

TEST(BadInput, ThreePointsAreDegenerate) {
  expect_refused_points({0, 0, 0, 1, 0, 0, 0, 1, 0}, ErrorCode::kDegenerate,
                        {"3 points", "at least 4"});
}

TEST(BadInput, FourCoplanarPointsSpanOnlyAPlane) {
  expect_refused_points({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, ErrorCode::kDegenerate,
                        {"input spans only a plane: no tetrahedra"});
}

TEST(BadInput, AllPointsCoplanarSpanOnlyAPlane) {
  expect_refused_points(generate_points(Distribution::kCoplanar, 3000, 4), ErrorCode::kDegenerate,
                        {"input spans only a plane: no tetrahedra"});
}

TEST(BadInput, AllPointsCollinearSpanOnlyALine) {
  expect_refused_points(generate_points(Distribution::kCollinear, 3000, 4),
                        ErrorCode::kDegenerate, {"input spans only a line: no tetrahedra"});
}

TEST(BadInput, AllPointsEqualIsOneDistinctPoint) {
  std::vector<double> xyz;
  for (int i = 0; i < 500; ++i) xyz.insert(xyz.end(), {0.25, -3.5, 7});
  expect_refused_points(xyz, ErrorCode::kDegenerate, {"only 1 distinct points"});
}

TEST(BadInput, ThreeDistinctPointsAmongManyCopiesAreDegenerate) {
  std::vector<double> xyz;
  for (int i = 0; i < 300; ++i) xyz.insert(xyz.end(), {double(i % 3), double(i % 3 == 1), 0});
  expect_refused_points(xyz, ErrorCode::kDegenerate, {"only 3 distinct points"});
}

TEST(BadInput, NinetyNinePercentDuplicatesTriangulateAndVerify) {
  const std::vector<double> distinct = generate_points(Distribution::kUniform, 50, 8);
  std::vector<double> xyz(distinct);
  std::mt19937_64 rng(3);
  while (xyz.size() < 3 * 5000) {
    std::size_t k = rng() % 50;
    xyz.insert(xyz.end(), distinct.begin() + 3 * k, distinct.begin() + 3 * k + 3);
  }
  Triangulation tri = expect_valid(xyz);
  EXPECT_EQ(tri.duplicates, 4950u);
  for (std::size_t i = 50; i < 5000; ++i) EXPECT_LT(tri.vertex_map[i], 50u);
}

TEST(BadInput, DuplicatesAtTheFrontMapToTheFirstCopy) {
  std::vector<double> xyz;
  for (int i = 0; i < 10; ++i) xyz.insert(xyz.end(), {0.5, 0.5, 0.5});
  for (double v : cube()) xyz.push_back(v);
  Triangulation tri = expect_valid(xyz);
  EXPECT_EQ(tri.duplicates, 9u);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(tri.vertex_map[i], 0u);
}

// NaN, +Inf and -Inf in each coordinate slot of one point.
struct NonFinite {
  int coordinate;  // 0 x, 1 y, 2 z
  double value;
  const char* words;
  const char* name;
};

class NonFiniteCoordinate : public testing::TestWithParam<NonFinite> {};

TEST_P(NonFiniteCoordinate, IsInvalidInputNamingPointAndCoordinate) {
  const NonFinite& c = GetParam();
  std::vector<double> xyz = cube();
  xyz[3 * 5 + c.coordinate] = c.value;
  const std::string slot = std::string("coordinate ") + "xyz"[c.coordinate];
  expect_refused_points(xyz, ErrorCode::kInvalidInput, {"point 5", slot, c.words});
}

INSTANTIATE_TEST_SUITE_P(
    BadInput, NonFiniteCoordinate,
    testing::Values(NonFinite{0, kNaN, "is NaN", "XNaN"}, NonFinite{1, kNaN, "is NaN", "YNaN"},
                    NonFinite{2, kNaN, "is NaN", "ZNaN"}, NonFinite{0, kInf, "infinite", "XInf"},
                    NonFinite{1, kInf, "infinite", "YInf"}, NonFinite{2, kInf, "infinite", "ZInf"},
                    NonFinite{0, -kInf, "infinite", "XMinusInf"},
                    NonFinite{1, -kInf, "infinite", "YMinusInf"},
                    NonFinite{2, -kInf, "infinite", "ZMinusInf"}),
    [](const testing::TestParamInfo<NonFinite>& info) { return std::string(info.param.name); });

TEST(BadInput, NaNInTheFirstPointIsNamed) {
  std::vector<double> xyz = cube();
  xyz[0] = kNaN;
  expect_refused_points(xyz, ErrorCode::kInvalidInput, {"point 0", "coordinate x", "is NaN"});
}

// The coordinates are checked in chunks on every thread: the first bad one is named, not the
// first of whichever chunk finished first ...
TEST(BadInput, FirstOfSeveralBadCoordinatesInALargeInputIsNamed) {
  std::vector<double> xyz = generate_points(Distribution::kUniform, 200000, 4);
  xyz[3 * 190000 + 1] = kNaN;
  xyz[3 * 150001 + 2] = kInf;
  xyz[3 * 150001 + 0] = 1e300;
  for (int threads : {1, 2, 3}) {
    Options opt;
    opt.threads = threads;
    expect_refused_points(xyz, ErrorCode::kInvalidInput,
                          {"point 150001", "coordinate x", "outside the supported range"}, opt);
  }
}

// ... and the bounding box (which the predicates' static filters are scaled to) covers
// every chunk.
TEST(BadInput, BoundingBoxOfALargeInputHasExtremesFromEveryChunk) {
  std::vector<double> xyz = generate_points(Distribution::kUniform, 100000, 6);
  xyz[3 * 0 + 0] = -2;
  xyz[3 * 50000 + 1] = 3;
  xyz.insert(xyz.end(), {-3, 0.5, 0.5, 0.5, -5, 0.5, 0.5, 0.5, 6});
  for (int threads : {1, 2, 3}) {
    Runtime rt;
    rt.threads = threads;
    const Box b = checked_bounding_box(rt, xyz.data(), xyz.size() / 3);
    EXPECT_EQ(b.lo[0], -3);
    EXPECT_EQ(b.lo[1], -5);
    EXPECT_EQ(b.hi[1], 3);
    EXPECT_EQ(b.hi[2], 6);
    EXPECT_GT(b.lo[2], 0);
    EXPECT_LT(b.hi[0], 1);
  }
}

TEST(BadInput, HugeCoordinateIsOutsideTheSupportedRange) {
  std::vector<double> xyz = cube();
  xyz[3 * 6 + 2] = 1e300;
  expect_refused_points(xyz, ErrorCode::kInvalidInput,
                        {"point 6", "coordinate z", "1e+300", "outside the supported range"});
}

TEST(BadInput, NegativeHugeCoordinateIsOutsideTheSupportedRange) {
  std::vector<double> xyz = cube();
  xyz[3 * 2] = -1e300;
  expect_refused_points(xyz, ErrorCode::kInvalidInput,
                        {"point 2", "coordinate x", "outside the supported range"});
}

TEST(BadInput, SmallestSubnormalIsRefusedNamingThePoint) {
  std::vector<double> xyz = cube();
  xyz[3 * 3 + 1] = std::numeric_limits<double>::denorm_min();
  expect_refused_points(xyz, ErrorCode::kInvalidInput,
                        {"point 3", "coordinate y", "outside the supported range"});
}

TEST(BadInput, LargeSubnormalIsRefusedNamingThePoint) {
  std::vector<double> xyz = cube();
  xyz[3 * 7] = -1e-310;
  expect_refused_points(xyz, ErrorCode::kInvalidInput, {"point 7", "coordinate x", "outside"});
}

TEST(BadInput, JustBelowTwoToTheMinus140IsRefused) {
  std::vector<double> xyz = cube();
  xyz[3 * 4 + 1] = std::nextafter(0x1p-140, 0.0);
  expect_refused_points(xyz, ErrorCode::kInvalidInput, {"point 4", "coordinate y", "2^-140"});
}

TEST(BadInput, JustAboveTwoToThe140IsRefused) {
  std::vector<double> xyz = cube();
  xyz[3 * 1 + 2] = std::nextafter(0x1p140, kInf);
  expect_refused_points(xyz, ErrorCode::kInvalidInput, {"point 1", "coordinate z", "2^140"});
}

std::vector<double> scaled(std::vector<double> xyz, double factor) {
  for (double& v : xyz) v *= factor;
  return xyz;
}

TEST(BadInput, RangeEndsThemselvesTriangulateAndVerify) {
  expect_valid(scaled(cube(), 0x1p140 / 1.2));  // largest coordinate still <= 2^140
  std::vector<double> tiny = {0, 0, 0, 0x1p-140, 0, 0, 0, 0x1p-140, 0, 0, 0, 0x1p-140,
                              0x1p-139, 0x1p-139, 0x1p-139};
  expect_valid(tiny);
}

TEST(BadInput, TinyScaleInsideTheRangeTriangulatesAndVerifies) {
  expect_valid(scaled(generate_points(Distribution::kUniform, 3000, 6), 1e-30));
}

TEST(BadInput, HugeScaleInsideTheRangeTriangulatesAndVerifies) {
  expect_valid(scaled(generate_points(Distribution::kBall, 3000, 6), 1e40));
}

TEST(BadInput, MixedScalesTriangulateAndVerify) {
  std::vector<double> xyz = scaled(generate_points(Distribution::kUniform, 2000, 9), 1e-8);
  std::vector<double> far = scaled(generate_points(Distribution::kUniform, 2000, 10), 1e8);
  xyz.insert(xyz.end(), far.begin(), far.end());
  for (double v : scaled(cube(), 1e8)) xyz.push_back(v - 5e7);
  expect_valid(xyz);
}

TEST(BadInput, ThreadCountZeroMeansAllCores) {
  Options opt;
  opt.threads = 0;
  Triangulation tri = expect_valid(generate_points(Distribution::kUniform, 3000, 2), opt);
  EXPECT_GE(tri.stats.threads, 1);
}

TEST(BadInput, ThreadCount1024IsAccepted) {
  Options opt;
  opt.threads = 1024;
  Triangulation tri = expect_valid(cube(), opt);
  EXPECT_EQ(tri.stats.threads, 1024);
}

TEST(BadInput, NegativeThreadCountIsUsageError) {
  Options opt;
  opt.threads = -1;
  expect_refused_points(cube(), ErrorCode::kUsage, {"thread count -1", "0..1024"}, opt);
}

TEST(BadInput, ThreadCountAbove1024IsUsageError) {
  Options opt;
  opt.threads = 1025;
  expect_refused_points(cube(), ErrorCode::kUsage, {"thread count 1025", "0..1024"}, opt);
}

TEST(BadInput, HugeThreadCountIsUsageErrorBeforeTheMemoryCheck) {
  Options opt;
  opt.threads = std::numeric_limits<int>::max();
  expect_refused([&] { triangulate(nullptr, std::size_t{1} << 40, opt); }, ErrorCode::kUsage,
                 {"0..1024"});
}

}  // namespace
}  // namespace dt3
