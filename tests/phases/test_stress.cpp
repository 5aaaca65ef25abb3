// test_stress.cpp - random degenerate point sets (small integer lattices, points on a few
// lattice planes or spheres, many duplicates) triangulated with random thread counts 1..8:
// every result passes the verifier and the tet set is the same for every thread count.
// Built twice: the default run (a few seconds) and, with DT3_STRESS_SLOW, many more sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "dt3/error.hpp"
#include "dt3/triangulate.hpp"
#include "dt3/verify.hpp"

namespace dt3 {
namespace {

#ifdef DT3_STRESS_SLOW
constexpr int kSmallSets = 600, kWideSets = 40, kThreadTries = 4;
#else
constexpr int kSmallSets = 150, kWideSets = 6, kThreadTries = 3;
#endif

using Rng = std::mt19937_64;
using Point = std::array<int, 3>;

int below(Rng& rng, int n) { return static_cast<int>(rng() % static_cast<std::uint64_t>(n)); }

// Lattice points of [0, side)^3 satisfying keep(p).
template <class Keep>
std::vector<Point> lattice(int side, Keep keep) {
  std::vector<Point> out;
  for (int x = 0; x < side; ++x)
    for (int y = 0; y < side; ++y)
      for (int z = 0; z < side; ++z)
        if (keep(Point{x, y, z})) out.push_back({x, y, z});
  return out;
}

// Points on 1 to 3 lattice planes a.p = c with a in {-1,0,1}^3, and a few points off them.
std::vector<Point> on_planes(Rng& rng, int side) {
  std::vector<std::array<int, 4>> planes;
  for (int k = 1 + below(rng, 3); k > 0; --k) {
    std::array<int, 4> pl{};
    while (pl[0] == 0 && pl[1] == 0 && pl[2] == 0)
      for (int i = 0; i < 3; ++i) pl[i] = below(rng, 3) - 1;
    pl[3] = below(rng, side);
    planes.push_back(pl);
  }
  std::vector<Point> pts = lattice(side, [&](const Point& p) {
    for (const auto& pl : planes)
      if (pl[0] * p[0] + pl[1] * p[1] + pl[2] * p[2] == pl[3]) return true;
    return false;
  });
  for (int k = below(rng, 3); k > 0; --k)
    pts.push_back({below(rng, side), below(rng, side), below(rng, side)});
  return pts;
}

// Lattice points on 1 to 3 spheres |p - c|^2 = r2 around a lattice centre (many co-spherical).
std::vector<Point> on_spheres(Rng& rng, int side) {
  const int c = side / 2;
  std::vector<int> radii;
  for (int k = 1 + below(rng, 3); k > 0; --k) radii.push_back(1 + below(rng, c * c * 2));
  return lattice(side, [&](const Point& p) {
    int d = (p[0] - c) * (p[0] - c) + (p[1] - c) * (p[1] - c) + (p[2] - c) * (p[2] - c);
    return std::find(radii.begin(), radii.end(), d) != radii.end();
  });
}

// One random set: a family, a random subset of it in random order, then duplicates.
std::vector<double> random_set(Rng& rng, bool wide) {
  const int side = wide ? 16 : (below(rng, 2) ? 4 : 8);
  std::vector<Point> pts;
  while (pts.empty()) {  // a sphere like r^2 = 7 holds no lattice point: draw again
    switch (below(rng, 3)) {
      case 0: {
        const int n = wide ? 2500 + below(rng, 1500) : 4 + below(rng, 150);
        for (int i = 0; i < n; ++i)
          pts.push_back({below(rng, side), below(rng, side), below(rng, side)});
        break;
      }
      case 1: pts = on_planes(rng, side); break;
      default: pts = on_spheres(rng, side); break;
    }
  }
  std::shuffle(pts.begin(), pts.end(), rng);
  const int size = static_cast<int>(pts.size());
  // Wide sets keep at least half, so the parallel drivers (2048 elements and up) engage.
  pts.resize(static_cast<std::size_t>(wide ? (size + 1) / 2 + below(rng, 1 + size / 2)
                                           : 1 + below(rng, size)));
  for (int k = below(rng, 1 + static_cast<int>(pts.size()) / 2); k > 0; --k)
    pts.push_back(pts[static_cast<std::size_t>(below(rng, static_cast<int>(pts.size())))]);
  std::vector<double> xyz;
  for (const Point& p : pts) xyz.insert(xyz.end(), {double(p[0]), double(p[1]), double(p[2])});
  return xyz;
}

std::vector<std::array<std::uint32_t, 4>> tet_set(const Triangulation& tri) {
  std::vector<std::array<std::uint32_t, 4>> q(tri.size());
  for (std::size_t t = 0; t < tri.size(); ++t) {
    std::copy_n(&tri.tets[4 * t], 4, q[t].begin());
    std::sort(q[t].begin(), q[t].end());
  }
  std::sort(q.begin(), q.end());
  return q;
}

// The set as text, to paste into a reproducer.
std::string describe(const std::vector<double>& xyz) {
  std::ostringstream o;
  o << xyz.size() / 3 << " points:";
  if (xyz.size() > 3 * 200) return o.str() + " (too many to list)";
  for (std::size_t i = 0; i < xyz.size(); i += 3)
    o << " " << xyz[i] << "," << xyz[i + 1] << "," << xyz[i + 2];
  return o.str();
}

// Outcome of one run: the tet set, or the error code for a set with no tetrahedra.
struct Outcome {
  int error = 0;
  std::vector<std::array<std::uint32_t, 4>> tets;
  bool operator==(const Outcome&) const = default;
};

Outcome run(const std::vector<double>& xyz, int threads, bool verify) {
  Options opt;
  opt.threads = threads;
  Outcome out;
  try {
    Triangulation tri = triangulate(xyz.data(), xyz.size() / 3, opt);
    if (verify) {
      VerifyReport rep = verify_delaunay(xyz.data(), xyz.size() / 3, tri.tets.data(), tri.size());
      EXPECT_TRUE(rep.ok) << rep.summary() << "\n" << describe(xyz);
    }
    out.tets = tet_set(tri);
  } catch (const Error& e) {
    // Degenerate sets (all on a plane or line, under 4 distinct points) are refused, nothing else.
    EXPECT_EQ(e.code(), ErrorCode::kDegenerate) << e.what() << "\n" << describe(xyz);
    out.error = e.exit_code();
  }
  return out;
}

void stress(std::uint64_t seed, int sets, bool wide) {
  Rng rng(seed);
  int triangulated = 0;
  for (int s = 0; s < sets; ++s) {
    std::vector<double> xyz = random_set(rng, wide);
    SCOPED_TRACE("seed " + std::to_string(seed) + " set " + std::to_string(s));
    Outcome reference = run(xyz, 1, true);
    triangulated += reference.error == 0;
    for (int k = 0; k < kThreadTries; ++k) {
      int threads = 1 + below(rng, 8);
      ASSERT_EQ(run(xyz, threads, false), reference)
          << threads << " threads differ from 1 thread on " << describe(xyz);
    }
    if (testing::Test::HasFatalFailure()) return;
  }
  // The families are mostly 3D: most sets must really have been triangulated.
  EXPECT_GT(triangulated, sets / 2);
}

TEST(Stress, SmallLatticeSetsSameTetsForEveryThreadCount) { stress(1, kSmallSets, false); }
TEST(Stress, WideLatticeSetsSameTetsForEveryThreadCount) { stress(2, kWideSets, true); }

}  // namespace
}  // namespace dt3
