// test_triangulate.cpp - the whole triangulator against the verifier and against CGAL.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "dt3/error.hpp"
#include "dt3/generate.hpp"
#include "dt3/triangulate.hpp"
#include "dt3/verify.hpp"
#include "phases/batches.hpp"
#include "phases/cavity_inserter.hpp"
#include "phases/cavity_parallel.hpp"
#include "phases/output.hpp"
#include "phases/state.hpp"
#include "support/cgal_dt.hpp"
#include "support/mesh_links.hpp"
#include "support/test_scale.hpp"

namespace dt3 {
namespace {

Triangulation run(const std::vector<double>& xyz, int threads = 2, Kernel kernel = Kernel::kCavity) {
  Options opt;
  opt.threads = threads;
  opt.kernel = kernel;
  return triangulate(xyz.data(), xyz.size() / 3, opt);
}

Triangulation run_flip(const std::vector<double>& xyz) { return run(xyz, 2, Kernel::kFlip); }

void expect_verified(const std::vector<double>& xyz, const Triangulation& tri) {
  VerifyReport rep = verify_delaunay(xyz.data(), xyz.size() / 3, tri.tets.data(), tri.size());
  EXPECT_TRUE(rep.ok) << rep.summary() << "\n" << (rep.problems.empty() ? "" : rep.problems[0]);
}

struct Case {
  Distribution dist;
  std::size_t n;
};

class Distributions : public ::testing::TestWithParam<Case> {};

TEST_P(Distributions, VerifiesAndMatchesCgal) {
  const Case c = GetParam();
  const std::size_t n = test::scaled(c.n);  // the name keeps c.n: it is fixed at discovery
  std::vector<double> xyz = generate_points(c.dist, n, 7);
  Triangulation tri = run_flip(xyz);  // the paper's kernel; CavityKernel below has the other
  expect_verified(xyz, tri);
  test::expect_links_match_tets(tri);
  // The perturbation is CGAL's, so the tets agree even on degenerate input (grid).
  std::vector<std::uint32_t> cgal = test::cgal_delaunay(xyz.data(), n);
  EXPECT_EQ(test::canonical_tets(tri.tets), test::canonical_tets(cgal));
}

INSTANTIATE_TEST_SUITE_P(
    Paper, Distributions,
    ::testing::Values(Case{Distribution::kUniform, 10000}, Case{Distribution::kGaussian, 10000},
                      Case{Distribution::kGrid, 10000}, Case{Distribution::kBall, 10000},
                      Case{Distribution::kSphere, 10000}, Case{Distribution::kUniform, 100000},
                      Case{Distribution::kGaussian, 100000}, Case{Distribution::kGrid, 100000},
                      Case{Distribution::kBall, 100000}, Case{Distribution::kSphere, 100000}),
    [](const auto& info) {
      return std::string(distribution_name(info.param.dist)) + "_" + std::to_string(info.param.n);
    });

// The cavity kernel (Bowyer-Watson in parallel ranges) on the paper's five distributions:
// verified, the neighbours consistent, the same tets as CGAL; with --check's invariants after
// every batch on the grid, whose co-spherical and coplanar sets are where weak code dies.
class CavityKernel : public ::testing::TestWithParam<Case> {};

TEST_P(CavityKernel, VerifiesAndMatchesCgal) {
  const Case c = GetParam();
  // (a lattice needs a cube; the name keeps c.n)
  const std::size_t n = c.dist == Distribution::kLattice ? c.n : test::scaled(c.n);
  std::vector<double> xyz = generate_points(c.dist, n, 7);
  Options opt;
  opt.threads = 2;
  opt.kernel = Kernel::kCavity;
  opt.check = c.dist == Distribution::kGrid;
  Triangulation tri = triangulate(xyz.data(), n, opt);
  EXPECT_EQ(tri.stats.flips23 + tri.stats.flips32, 0u);
  EXPECT_EQ(tri.stats.stars_rebuilt, 0u);  // each batch ends exactly Delaunay
  if (c.dist == Distribution::kUniform) {  // the second, slab pass ran and took most points
    EXPECT_GT(tri.stats.cavity_slab, 0u);
    EXPECT_LT(tri.stats.cavity_serial, tri.stats.cavity_slab / 2);
  }
  expect_verified(xyz, tri);
  test::expect_links_match_tets(tri);
  EXPECT_EQ(test::canonical_tets(tri.tets), test::canonical_tets(run_flip(xyz).tets));
  if (c.dist != Distribution::kDuplicates)  // (CGAL is given every copy)
    EXPECT_EQ(test::canonical_tets(tri.tets), test::canonical_tets(test::cgal_delaunay(xyz.data(), n)));
}

INSTANTIATE_TEST_SUITE_P(
    Paper, CavityKernel,
    ::testing::Values(Case{Distribution::kUniform, 100000}, Case{Distribution::kGaussian, 100000},
                      Case{Distribution::kGrid, 100000}, Case{Distribution::kBall, 100000},
                      Case{Distribution::kSphere, 100000}, Case{Distribution::kLattice, 27000},
                      Case{Distribution::kPlanes, 20000}, Case{Distribution::kDuplicates, 50000}),
    [](const auto& info) {
      return std::string(distribution_name(info.param.dist)) + "_" + std::to_string(info.param.n);
    });

TEST(Degenerate, Lattice20AllCubesCospherical) {
  std::vector<double> xyz = generate_points(Distribution::kLattice, 8000, 1);
  Triangulation tri = run(xyz);
  expect_verified(xyz, tri);
  EXPECT_EQ(test::canonical_tets(tri.tets), test::canonical_tets(test::cgal_delaunay(xyz.data(), 8000)));
}

// The centre of a shell of 2550 exactly co-spherical lattice points (x^2+y^2+z^2 = 255^2) is in
// conflict with every tet inside the shell, so its cavity's boundary has thousands of
// vertices: more than the cavity kernel's pairing table has ids, which makes it pair the new
// facets by a sort instead. (Points outside the shell make the input big enough for batches.)
TEST(Degenerate, CavityKernelCentreOfACosphericalShell) {
  std::vector<double> xyz;
  const int r = 255;
  for (int x = -r; x <= r; ++x)
    for (int y = -r; y <= r; ++y) {
      const int z2 = r * r - x * x - y * y;
      const int z = z2 < 0 ? -1 : static_cast<int>(std::lround(std::sqrt(double(z2))));
      if (z < 0 || z * z != z2) continue;
      xyz.insert(xyz.end(), {double(x), double(y), double(z)});
      if (z) xyz.insert(xyz.end(), {double(x), double(y), double(-z)});
    }
  ASSERT_EQ(xyz.size(), 3u * 2550);
  std::uint64_t h = 3;
  auto next = [&] {  // a fixed LCG: the same points on every platform
    h = h * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<int>(h >> 33) % 2001 - 1000;
  };
  while (xyz.size() < 3 * 8000) {
    const int p[3] = {next(), next(), next()};
    if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] > 300 * 300) xyz.insert(xyz.end(), {double(p[0]), double(p[1]), double(p[2])});
  }
  xyz.insert(xyz.end(), {0.0, 0.0, 0.0});
  Triangulation tri = run(xyz);
  EXPECT_GT(tri.stats.cavity_sorted, 0u);
  expect_verified(xyz, tri);
  test::expect_links_match_tets(tri);
  EXPECT_EQ(test::canonical_tets(tri.tets), test::canonical_tets(test::cgal_delaunay(xyz.data(), xyz.size() / 3)));
}

// The centre of N exactly co-spherical lattice points (x^2+y^2+z^2 = 74, 120 of them), for N
// on both sides of where its cavity's boundary outgrows the pairing table's ids (71 -> 72 as
// the points are ordered today): the new facets are paired by directed edges in the table,
// then by the sort, and the two must agree with CGAL at the edge. (The table once paired by
// undirected edges; the cap is the same 63 ids.)
TEST(Degenerate, CavityKernelShellCentreAtTheIdTableEdge) {
  std::vector<double> shell;
  for (int x = -8; x <= 8; ++x)
    for (int y = -8; y <= 8; ++y)
      for (int z = -8; z <= 8; ++z)
        if (x * x + y * y + z * z == 74) shell.insert(shell.end(), {double(x), double(y), double(z)});
  ASSERT_EQ(shell.size(), 3u * 120);
  std::size_t by_ids = 0, by_sort = 0;
  for (std::size_t n = 60; n <= 84; ++n) {
    std::vector<double> xyz(shell.begin(), shell.begin() + 3 * static_cast<std::ptrdiff_t>(n));
    xyz.insert(xyz.end(), {0.0, 0.0, 0.0});
    Triangulation tri = run(xyz, 1);
    expect_verified(xyz, tri);
    test::expect_links_match_tets(tri);
    EXPECT_EQ(test::canonical_tets(tri.tets), test::canonical_tets(test::cgal_delaunay(xyz.data(), n + 1))) << n;
    (tri.stats.cavity_sorted > 0 ? by_sort : by_ids) += 1;
  }
  EXPECT_GT(by_ids, 0u);
  EXPECT_GT(by_sort, 0u);
}

// Points on a sphere and its centre, which comes late in curve order: every tet of the sphere
// points has about the sphere as circumsphere, so the centre's cavity is nearly the whole
// mesh, with more boundary facets than its run (or pass) has slots left. A point refused
// for want of slots must leave its cavity unmarked (it once kept the cavity's marks, and the
// next insertion read a marker as a vertex).
TEST(Degenerate, CavityKernelCentreOfASphereOutOfSlots) {
  const std::size_t n = 20000;
  std::vector<double> xyz;
  const double golden = 3.0 - std::sqrt(5.0);  // Fibonacci sphere: deterministic, near-even
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * double(i) + 1.0) / double(n), r = std::sqrt(1.0 - z * z);
    const double a = 3.14159265358979323846 * golden * double(i);
    xyz.insert(xyz.end(), {r * std::cos(a), r * std::sin(a), z});
  }
  xyz.insert(xyz.end(), {0.0, 0.0, 0.0});
  const auto cgal = test::canonical_tets(test::cgal_delaunay(xyz.data(), n + 1));
  for (int threads : {1, 2}) {
    Triangulation tri = run(xyz, threads);
    expect_verified(xyz, tri);
    test::expect_links_match_tets(tri);
    EXPECT_EQ(test::canonical_tets(tri.tets), cgal) << threads << " threads";
  }
}

// Every batch of the cavity kernel as the pipeline runs them (the last by LastBatch), with
// before(s, batch) ahead of each and after(batch stats) behind it, the mesh checked after
// each; then the output, verified and compared with CGAL.
template <class Before, class After>
static void run_batches(const std::vector<double>& xyz, int threads, Before&& before, After&& after) {
  const std::size_t n = xyz.size() / 3;
  DelaunayState s;
  s.rt.threads = threads;
  s.flip_scratch = false;
  Triangulation tri;
  setup_phase(s, xyz.data(), n, tri);
  insert_remaining(s);
  for (int batch = 0; s.active_level > 0; ++batch) {
    std::optional<LastBatch> last = activate_next_cavity_batch(s);
    before(s, batch);
    after(insert_batch_by_cavity(s, last ? &*last : nullptr));
    ASSERT_TRUE(s.pending.empty());
    ASSERT_EQ(check_mesh(s.mesh, s.pts.data()), "");
    ASSERT_EQ(s.run_pace.size(), s.run_pace.empty() ? 0u : static_cast<std::size_t>(threads));
    for (double p : s.run_pace) EXPECT_GT(p, 0.0);
  }
  write_output(s, tri);
  expect_verified(xyz, tri);
  test::expect_links_match_tets(tri);
  EXPECT_EQ(test::canonical_tets(tri.tets), test::canonical_tets(test::cgal_delaunay(xyz.data(), n)));
}

// Each run of a batch gets slots for the rate of the batch before (plus a margin), so a batch
// that makes more tets per point than the one before runs out of slots: the points left go
// to the slab pass and then one by one. Here the rate is far too low for every batch.
// With one thread, the points a run's slots did not cover went to insert_remaining(), whose
// per-tet marks took 4 bytes per tet (sphere shell, 1M points: 508 points, peak 286 -> 339
// MB); they now go in one by one by the cavity kernel's own serial pass, as with two.
static void run_out_of_slots(int threads) {
  const std::size_t n = test::scaled(60000);
  std::size_t slab = 0, serial = 0;
  run_batches(
      generate_points(Distribution::kUniform, n, 5), threads, [](DelaunayState& s, int) { s.cavity_rate = 1.0; },
      [&](const CavityBatchStats& b) { slab += b.slab, serial += b.serial; });
  if (threads > 1) EXPECT_GT(slab, n / 2);  // most points were left by their run
  else EXPECT_GT(serial, n / 2);             // ... and with one run, to the serial pass
}

// The slab pass takes over what each run left of its slots, topped up from the free list and
// then the mesh's end: here a run left given slots 6, 7 and fresh 50..54.
TEST(CavityKernel, SlabSlotsAreARunsLeftoverToppedUp) {
  DelaunayState s;
  s.flip_scratch = false;
  s.mesh.resize(100);
  const std::vector<TetId> given = {5, 6, 7};
  const cavity::SlotBlock left{given.data(), given.size(), 50, 1, 8};
  auto slots = [](const cavity::SlotBlock& b) {
    std::vector<TetId> v;
    for (std::size_t j = b.lo; j < b.hi; ++j) v.push_back(b.at(j));
    return v;
  };
  std::vector<TetId> list;
  EXPECT_EQ(slots(cavity::topped_up(s, left, 7, list)), (std::vector<TetId>{6, 7, 50, 51, 52, 53, 54}));
  EXPECT_EQ(s.mesh.size(), 100u);
  s.free_slots = {90, 91};
  EXPECT_EQ(slots(cavity::topped_up(s, left, 10, list)),
            (std::vector<TetId>{6, 7, 90, 91, 100, 50, 51, 52, 53, 54}));
  EXPECT_EQ(s.mesh.size(), 101u);  // one fresh slot at the end
  EXPECT_TRUE(s.free_slots.empty());

  // A block of two fresh runs (the last batch's second step: what its first step left, then
  // a block of its own), here given 5, fresh 20..22 and then 60..63, from its third slot on:
  cavity::SlotBlock two{given.data(), 1, 20, 2, 8};
  two.n_fresh = 3, two.fresh2 = 60;
  EXPECT_EQ(slots(two), (std::vector<TetId>{21, 22, 60, 61, 62, 63}));
  EXPECT_EQ(slots(cavity::topped_up(s, two, 6, list)), (std::vector<TetId>{21, 22, 60, 61, 62, 63}));
  two.lo = 5;  // past the first run: the second alone
  EXPECT_EQ(slots(cavity::topped_up(s, two, 4, list)), (std::vector<TetId>{101, 61, 62, 63}));  // listed first

  // Such a block is made by joining a first step's leftover (given 6, 7, fresh 50..54 of
  // `left`) and a part of the sequence (given 5, then fresh 30..), listed slots first:
  const cavity::SlotBlock seq{given.data(), 1, 30, 0, 4};
  std::vector<TetId> joined_list;
  const cavity::SlotBlock joined = cavity::joined_slots(left, seq, joined_list);
  EXPECT_EQ(slots(joined), (std::vector<TetId>{6, 7, 5, 50, 51, 52, 53, 54, 30, 31, 32}));
  EXPECT_EQ(joined_list.size(), 3u);  // the fresh slots stay runs
  EXPECT_THROW(cavity::joined_slots(two, seq, joined_list), Error);  // two runs already: a bug
}

// The runs of a batch are cut by the threads' paces in an earlier batch (one core of the
// benchmark machine ran slower than the other), so their borders lie anywhere on the curve,
// not at an even cut. Here every batch is cut unevenly, the slower thread first and then
// last, on a lattice and on uniform points, with 2 and 3 threads; the runs' sizes show the
// cut. (A 30^3 lattice had one batch big enough to cut, so the first run was never the slow
// one there; 40^3 has two.)
static void uneven_runs(Distribution dist, int threads) {
  const std::size_t n = 64000;  // two batches to cut, the last under kTwoStepRun a run
  int slow = 0;
  std::size_t uneven = 0;
  bool last = false;
  run_batches(
      generate_points(dist, n, 3), threads,
      [&](DelaunayState& s, int batch) {
        slow = batch % 2 ? threads - 1 : 0;
        s.run_pace.assign(static_cast<std::size_t>(threads), 1e-6);
        s.run_pace[static_cast<std::size_t>(slow)] = 4e-6;
        last = s.active_level == 0;
      },
      [&](const CavityBatchStats& b) {
        if (b.run_points.size() != static_cast<std::size_t>(threads)) return;  // a batch too small to cut
        // (a last batch of kTwoStepRun points a run or more would be cut again by the paces
        // of its first step: these inputs stay under, so s.run_pace cuts every batch)
        if (last) EXPECT_LT(b.run_points[0], kTwoStepRun);
        // the slow thread's share is 3/4 of the others' (the floor), never more
        for (int k = 0; k < threads; ++k)
          if (k != slow) EXPECT_LT(b.run_points[slow] * 5, b.run_points[k] * 4) << k;
        ++uneven;
      });
  EXPECT_GE(uneven, 2u);  // both the first and the last run were the slow one
}

TEST(CavityKernel, UnevenRunsOnALattice) {
  uneven_runs(Distribution::kLattice, 2);
  uneven_runs(Distribution::kLattice, 3);
}
TEST(CavityKernel, UnevenRunsOnUniformPoints) {
  uneven_runs(Distribution::kUniform, 2);
  uneven_runs(Distribution::kUniform, 3);
}

// The runs are cut by a thread's pace only when two batches in a row saw it more than 5% off
// the mean on the same side, by the one nearer the mean. The regression: one batch's slow thread
// (3.42 against 2.28 us a point, 1M uniform points) was as fast as the other in the next batch,
// and the cut by the one batch left a core idle for a quarter of it.
TEST(CavityKernel, RunsAreCutByAPaceSeenInTwoBatches) {
  DelaunayState s;
  next_run_pace(s, {2.75e-6, 2.25e-6}, 6000);  // a first witness
  EXPECT_TRUE(s.run_pace.empty());
  next_run_pace(s, {3.42e-6, 2.28e-6}, 50000);  // thread 0 slower in both
  ASSERT_EQ(s.run_pace.size(), 2u);
  EXPECT_NEAR(s.run_pace[0], 1.1, 1e-9);  // the nearer the mean: 2.75 / 2.5, not 3.42 / 2.85
  EXPECT_NEAR(s.run_pace[1], 0.9, 1e-9);

  next_run_pace(s, {2.81e-6, 3.54e-6}, 50000);  // now thread 1 slower: even again
  EXPECT_EQ(s.run_pace, (std::vector<double>{1.0, 1.0}));

  next_run_pace(s, {2.90e-6, 3.60e-6}, 50000);  // thread 1 slower twice
  EXPECT_GT(s.run_pace[1], 1.05);
  next_run_pace(s, {2.12e-6, 2.18e-6}, 50000);  // within 5% of the mean: noise
  EXPECT_EQ(s.run_pace, (std::vector<double>{1.0, 1.0}));

  // Runs under kWitnessRun points change nothing; a batch of runs under kPacedRun is only a
  // witness for the next; a witness with another number of runs is none.
  s.run_pace = {1.1, 0.9};
  next_run_pace(s, {1.0e-6, 9.0e-6}, 1000);
  EXPECT_EQ(s.run_pace, (std::vector<double>{1.1, 0.9}));
  next_run_pace(s, {1.0e-6, 2.0e-6}, 20000);
  EXPECT_EQ(s.run_pace, (std::vector<double>{1.1, 0.9}));
  next_run_pace(s, {1.0e-6, 2.0e-6}, 40000);
  EXPECT_NEAR(s.run_pace[0], 2.0 / 3.0, 1e-9);
  next_run_pace(s, {1.0e-6, 2.0e-6, 3.0e-6}, 40000);
  EXPECT_NEAR(s.run_pace[0], 2.0 / 3.0, 1e-9);  // no witness with three runs: kept
  next_run_pace(s, {3.0e-6, 2.0e-6, 1.0e-6}, 40000);  // thread 0 slower now, faster before
  EXPECT_EQ(s.run_pace, (std::vector<double>{1.0, 1.0, 1.0}));
}

// The last batch's second step (two_step_pass): run k did [from_k, to_k) in the first and
// takes [cut_k, from_k) and [to_k, cut_k+1) in the second, in proportion to its speed.
TEST(CavityKernel, LastBatchIsCutAgainByThePacesOfItsFirstStep) {
  const std::vector<std::size_t> from{250, 750}, to{310, 790};  // 1000 points, 100 done
  // One speed: 450 points left to each (250 + 200; 50 + 400 of run 1's 510 after cut_1 = 510)
  EXPECT_EQ(balanced_cuts(from, to, {1.0, 1.0}, 1000), (std::vector<std::size_t>{0, 510, 1000}));
  // Run 1 a third slower: run 0 takes 900 * 1 / (1 + 0.75) = 514 (3/4 is the floor)
  EXPECT_EQ(balanced_cuts(from, to, {3.0, 4.0}, 1000), (std::vector<std::size_t>{0, 574, 1000}));
  // Run 1 twice as fast: its share would be more than 4/3 of run 0's; 3/4 again
  EXPECT_EQ(balanced_cuts(from, to, {2.0, 1.0}, 1000), (std::vector<std::size_t>{0, 445, 1000}));
  // The cut stays between what the runs did: never under to_0, never past from_1
  EXPECT_EQ(balanced_cuts({10, 20}, {20, 30}, {1.0, 1.0}, 1000), (std::vector<std::size_t>{0, 20, 1000}));
  EXPECT_EQ(balanced_cuts({400, 420}, {410, 1000}, {1.0, 1.0}, 1000), (std::vector<std::size_t>{0, 410, 1000}));
  // Three runs, one speed: 303 points left each, run 0 [0, 100) + [130, 333), ...
  EXPECT_EQ(balanced_cuts({100, 400, 800}, {130, 430, 830}, {1.0, 1.0, 1.0}, 1000),
            (std::vector<std::size_t>{0, 333, 666, 1000}));
  EXPECT_EQ(relative_paces({2.0e-6, 2.05e-6}), (std::vector<double>{1.0, 1.0}));  // noise
  const std::vector<double> r = relative_paces({2.0e-6, 3.0e-6});
  EXPECT_NEAR(r[0], 0.8, 1e-12);
  EXPECT_NEAR(r[1], 1.2, 1e-12);
}

TEST(CavityKernel, RunsOutOfSlotsWhenTheRateIsTooLow) { run_out_of_slots(2); }
TEST(CavityKernel, OneThreadRunOutOfSlotsStaysInTheKernel) { run_out_of_slots(1); }

// Grid points hold many exactly coplanar quadruples. Before the 4-4 flip, a facet whose 2-3
// would make a flat tet stayed stuck, later rounds inserted into the stuck regions, and 18.5%
// of 1M grid points (6.7% of 100K) were left non-Delaunay for the repair (which then took two
// thirds of the time). With it: 0.3-0.5%.
TEST(Degenerate, GridCoplanarQuadsFlip44) {
  std::vector<double> xyz = generate_points(Distribution::kGrid, test::scaled(40000), 1);
  Options opt;
  opt.threads = 2;
  opt.kernel = Kernel::kFlip;
  opt.check = true;  // mesh invariants after every phase, so a bad 4-4 relink fails here
  Triangulation tri = triangulate(xyz.data(), xyz.size() / 3, opt);
  EXPECT_GT(tri.stats.flips44, 0u);
  EXPECT_LT(tri.stats.nondelaunay_points_after_flip, xyz.size() / 3 / 50);  // < 2%
  expect_verified(xyz, tri);
  test::expect_links_match_tets(tri);
  EXPECT_EQ(test::canonical_tets(tri.tets),
            test::canonical_tets(test::cgal_delaunay(xyz.data(), xyz.size() / 3)));
}

// The last batch's points without a list: 200 vertices in four groups of 64, some inserted
// (vertex v with tet 10 v); each group starts from the last inserted vertex before it.
TEST(Batches, LastBatchNumbersTheFreeVerticesAndTheirStarts) {
  const std::vector<VertexId> in = {2, 3, 70, 130, 131, 199};
  LastBatch b;
  b.reset(200, 5);
  for (VertexId v : in) b.add_inserted(v, 10 * v);
  b.finish();
  ASSERT_EQ(b.size(), 194u);
  ASSERT_EQ(b.groups(), 4u);
  std::size_t k = 0;
  for (VertexId v = 0; v < 200; ++v) {
    const bool is_in = std::find(in.begin(), in.end(), v) != in.end();
    EXPECT_EQ(b.inserted(v), is_in) << v;
    if (!is_in) EXPECT_EQ(b.nth(k++), v) << k - 1;
  }
  const TetId start[4] = {5, 30, 700, 1310};  // before all, then 3, 70 and 131 (not 130)
  for (VertexId v = 0; v < 200; ++v) EXPECT_EQ(b.start_of(v), start[v / 64]) << v;
}

// On a spherical shell most points lie outside the hull of the points inserted before them,
// and a round inserts such a point only with its whole patch of hull facets: the hull lagged
// behind the interior, and 100K points took 115 rounds (1.4M: 146 rounds, 17 s). Hull seeds
// in the first batch, inserted by cavity, keep it up: 26 rounds.
TEST(Batches, SphereShellHullSeedsKeepTheRoundsFew) {
  std::vector<double> xyz = generate_points(Distribution::kSphere, test::scaled(100000), 7);
  Triangulation tri = run_flip(xyz);
  EXPECT_GT(tri.stats.first_batch, 0u);
  EXPECT_LT(tri.stats.rounds, 40u);
  expect_verified(xyz, tri);
  test::expect_links_match_tets(tri);
  EXPECT_EQ(test::canonical_tets(tri.tets),
            test::canonical_tets(test::cgal_delaunay(xyz.data(), xyz.size() / 3)));
}

TEST(Degenerate, PointsOnFourPlanes) {
  std::vector<double> xyz = generate_points(Distribution::kPlanes, 5000, 3);
  Triangulation tri = run(xyz);
  expect_verified(xyz, tri);
}

TEST(Degenerate, TenPercentDuplicatesMapToFirstOccurrence) {
  std::vector<double> xyz = generate_points(Distribution::kDuplicates, test::scaled(20000), 5);
  Triangulation tri = run(xyz);
  expect_verified(xyz, tri);
  const std::size_t n = xyz.size() / 3;
  std::size_t merged = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t r = tri.vertex_map[i];
    ASSERT_LE(r, i);
    ASSERT_TRUE(std::equal(&xyz[3 * i], &xyz[3 * i + 3], &xyz[3 * std::size_t(r)]));
    if (r != i) {
      ++merged;
      // r is the first occurrence: nothing before it is equal.
      ASSERT_EQ(tri.vertex_map[r], r);
    }
  }
  EXPECT_EQ(merged, tri.duplicates);
  EXPECT_GT(tri.duplicates, n / 20);
  std::set<std::uint32_t> used(tri.tets.begin(), tri.tets.end());
  for (std::uint32_t v : used) EXPECT_EQ(tri.vertex_map[v], v);
}

// The CLI frees its points in input_done: the library must not read them after it, with either
// kernel, duplicates included (their map is built at the very end).
TEST(InputDone, CalledOnceAndTheInputIsNotReadAfterIt) {
  const std::vector<double> xyz = generate_points(Distribution::kDuplicates, test::scaled(20000), 7);
  for (Kernel k : {Kernel::kCavity, Kernel::kFlip}) {
    const Triangulation plain = run(xyz, 2, k);
    std::vector<double> scratch = xyz;
    int calls = 0;
    Options opt;
    opt.threads = 2;
    opt.kernel = k;
    opt.input_done = [&] {
      ++calls;
      std::fill(scratch.begin(), scratch.end(), std::nan(""));
    };
    const Triangulation tri = triangulate(scratch.data(), scratch.size() / 3, opt);
    EXPECT_EQ(calls, 1);
    EXPECT_EQ(tri.tets, plain.tets);
    EXPECT_EQ(tri.neighbors, plain.neighbors);
    EXPECT_EQ(tri.vertex_map, plain.vertex_map);
  }
}

TEST(InputDone, NotCalledWhenSetUpFails) {
  const std::vector<double> line = {0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4, 4};
  Options opt;
  int calls = 0;
  opt.input_done = [&] { ++calls; };
  EXPECT_THROW(triangulate(line.data(), 5, opt), Error);
  EXPECT_EQ(calls, 0);
}

TEST(Determinism, SameTetsForOneTwoFourThreads) {
  std::vector<double> xyz = generate_points(Distribution::kGrid, test::scaled(30000), 11);
  auto one = test::canonical_tets(run(xyz, 1).tets);
  for (Kernel k : {Kernel::kCavity, Kernel::kFlip}) {
    EXPECT_EQ(one, test::canonical_tets(run(xyz, 2, k).tets));
    EXPECT_EQ(one, test::canonical_tets(run(xyz, 4, k).tets));
  }
}

TEST(Determinism, TwentyRunsWithTwoThreads) {
  std::vector<double> xyz = generate_points(Distribution::kUniform, 20000, 13);
  const std::size_t runs = test::scaled(20);
  for (Kernel k : {Kernel::kCavity, Kernel::kFlip}) {  // the very same arrays, order included
    auto first = run(xyz, 2, k).tets;
    for (std::size_t i = 0; i < runs; ++i) EXPECT_EQ(run(xyz, 2, k).tets, first) << "run " << i;
  }
}

TEST(Repair, NonFlippableFacetsOccurAndAreRepaired) {
  std::vector<double> xyz = generate_points(Distribution::kUniform, test::scaled(100000), 17);
  Triangulation tri = run_flip(xyz);
  EXPECT_GT(tri.stats.nondelaunay_facets_after_flip, 0u);
  EXPECT_GT(tri.stats.stars_rebuilt, 0u);
  expect_verified(xyz, tri);
}

TEST(BadInput, FewerThanFourPoints) {
  std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  try {
    run(xyz);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kDegenerate);
  }
}

TEST(BadInput, CoplanarAndCollinear) {
  for (Distribution d : {Distribution::kCoplanar, Distribution::kCollinear}) {
    std::vector<double> xyz = generate_points(d, 1000, 1);
    try {
      run(xyz);
      FAIL() << distribution_name(d);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kDegenerate);
      EXPECT_NE(std::string(e.what()).find(d == Distribution::kCoplanar ? "plane" : "line"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(BadInput, NanAndOutOfRange) {
  std::vector<double> xyz = generate_points(Distribution::kUniform, 100, 1);
  for (double bad : {std::nan(""), double(INFINITY), 1e300, 1e-300}) {
    std::vector<double> v = xyz;
    v[3 * 42 + 1] = bad;
    try {
      run(v);
      FAIL() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidInput);
      EXPECT_NE(std::string(e.what()).find("point 42"), std::string::npos) << e.what();
    }
  }
}

TEST(BadInput, ThreadCount) {
  std::vector<double> xyz = generate_points(Distribution::kUniform, 100, 1);
  for (int t : {-1, 1025}) {
    Options opt;
    opt.threads = t;
    EXPECT_THROW(triangulate(xyz.data(), 100, opt), Error);
  }
}

}  // namespace
}  // namespace dt3
