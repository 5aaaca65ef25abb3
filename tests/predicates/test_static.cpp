// test_static.cpp - class Predicates (static filter) against the free functions on streams
// of points sharing one box, as the triangulator uses it.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <vector>

#include "checks.hpp"
#include "gen.hpp"

namespace dt3::test {
namespace {

// A point cloud and the box around it.
struct Cloud {
  std::vector<Pt> pts;
  Pt lo, hi;
  explicit Cloud(std::vector<Pt> p) : pts(std::move(p)) {
    lo = hi = pts[0];
    for (const Pt& q : pts)
      for (int i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], q[i]);
        hi[i] = std::max(hi[i], q[i]);
      }
  }
  Predicates predicates() const { return Predicates(lo.data(), hi.data()); }
};

// Compares every entry point of pred with the free functions on random index tuples.
void compare_on(const Cloud& c, int tuples, Gen& g, CaseCount& n) {
  const Predicates pred = c.predicates();
  const int m = int(c.pts.size()) - 1;
  const double* prev[4] = {};
  bool have_prev = false;
  for (int i = 0; i < tuples; ++i) {
    const double* p[5];
    for (const double*& q : p) q = c.pts[g.integer(0, m)].data();
    ASSERT_EQ(pred.orient3d(p[0], p[1], p[2], p[3]), orient3d(p[0], p[1], p[2], p[3]));
    ASSERT_EQ(pred.insphere_exact(p[0], p[1], p[2], p[3], p[4]),
              insphere_exact(p[0], p[1], p[2], p[3], p[4]));
    Sign o = orient3d(p[0], p[1], p[2], p[3]);
    bool e_distinct = true;
    for (int k = 0; k < 4; ++k) e_distinct = e_distinct && p[k] != p[4];
    if (o == Sign::kNegative) std::swap(p[0], p[1]);
    if (o != Sign::kZero && e_distinct) {
      ASSERT_EQ(pred.insphere(p[0], p[1], p[2], p[3], p[4]),
                insphere(p[0], p[1], p[2], p[3], p[4]));
      // Paired with the positive tet before it, against this e where e is none of its
      // vertices: both lanes as the scalar calls, on the lattice cloud through the exact
      // stage and the perturbation too.
      const double* t0[4] = {prev[0], prev[1], prev[2], prev[3]};
      const double* t1[4] = {p[0], p[1], p[2], p[3]};
      bool prev_distinct = have_prev;
      for (int k = 0; k < 4; ++k) prev_distinct = prev_distinct && prev[k] != p[4];
      if (prev_distinct) {
        Sign out[2];
        pred.insphere_pair(t0, t1, p[4], out);
        ASSERT_EQ(out[0], pred.insphere(t0[0], t0[1], t0[2], t0[3], p[4]));
        ASSERT_EQ(out[1], pred.insphere(t1[0], t1[1], t1[2], t1[3], p[4]));
#if defined(DT3_PRED_PAIRS)
        // Each lane is bit for bit the scalar filter's value.
        const detail::Pair det = detail::insphere_det_pair(t0, t1, p[4]);
        const double lane[2] = {det[0], det[1]};
        ASSERT_EQ(std::bit_cast<std::uint64_t>(lane[0]),
                  std::bit_cast<std::uint64_t>(detail::insphere_eval(t0[0], t0[1], t0[2], t0[3], p[4]).det));
        ASSERT_EQ(std::bit_cast<std::uint64_t>(lane[1]),
                  std::bit_cast<std::uint64_t>(detail::insphere_eval(t1[0], t1[1], t1[2], t1[3], p[4]).det));
#endif
        n.add();
      }
      std::copy(p, p + 4, prev);
      have_prev = true;
    }
    n.add();
  }
}

TEST(StaticFilter, AgreesOnRandomCloud) {
  Gen g(401);
  std::vector<Pt> pts(2000);
  for (Pt& p : pts) p = g.uniform_point(-3, 5);
  CaseCount n;
  compare_on(Cloud(pts), 30000, g, n);
}

TEST(StaticFilter, AgreesOnLatticeCloud) {
  Gen g(402);
  std::vector<Pt> pts(500);
  for (Pt& p : pts) p = g.lattice_point(4);
  CaseCount n;
  compare_on(Cloud(pts), 30000, g, n);
}

TEST(StaticFilter, AgreesOnNudgedCospherical) {
  Gen g(403);
  std::vector<Pt> pts;
  for (int i = 0; i < 400; ++i) {
    Tuple t = g.cospherical_tuple(-2, i % 2 == 0);
    pts.insert(pts.end(), t.p, t.p + 5);
  }
  CaseCount n;
  compare_on(Cloud(pts), 30000, g, n);
}

// One rounded sphere filling the box: every 5-subset is nearly cospherical with
// differences as large as the box allows, the hardest case for the static bound.
TEST(StaticFilter, AgreesOnOneRoundedSphere) {
  Gen g(407);
  std::vector<Pt> pts(400);
  for (Pt& p : pts) {
    Pt d = g.uniform_point(-1, 1);
    double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int i = 0; i < 3; ++i) p[i] = 0.75 + 0.5 * d[i] / len;
  }
  CaseCount n;
  compare_on(Cloud(pts), 30000, g, n);
}

TEST(StaticFilter, AgreesOnFlatAndExtremeBoxes) {
  Gen g(404);
  CaseCount n;
  // All points on the plane z = 7: the z extent is 0, so both static bounds are 0.
  std::vector<Pt> flat(300);
  for (Pt& p : flat) p = {g.uniform(0, 1), g.uniform(0, 1), 7.0};
  compare_on(Cloud(flat), 10000, g, n);
  std::vector<Pt> huge(300), tiny(300), mixed(300);
  for (Pt& p : huge) p = {g.with_exponent(120, 139), g.with_exponent(120, 139), g.with_exponent(120, 139)};
  for (Pt& p : tiny) p = {g.with_exponent(-140, -120), g.with_exponent(-140, -120), g.with_exponent(-140, -120)};
  for (Pt& p : mixed) p = {g.with_exponent(-140, 139), g.with_exponent(-140, 139), g.with_exponent(-140, 139)};
  compare_on(Cloud(huge), 10000, g, n);
  compare_on(Cloud(tiny), 10000, g, n);
  compare_on(Cloud(mixed), 10000, g, n);
}

TEST(StaticFilter, DecidesMostRandomCases) {
  Gen g(405);
  std::vector<Pt> pts(1000);
  for (Pt& p : pts) p = g.uniform_point();
  Cloud c(pts);
  Predicates pred = c.predicates();
  reset_predicate_counts();
  const int kCalls = 20000;
  for (int i = 0; i < kCalls; ++i) {
    const double* p[5];
    for (const double*& q : p) q = c.pts[g.integer(0, 999)].data();
    pred.orient3d(p[0], p[1], p[2], p[3]);
    pred.insphere_exact(p[0], p[1], p[2], p[3], p[4]);
  }
  PredicateCounts k = predicate_counts();
  EXPECT_EQ(k.orient_static + k.orient_semistatic + k.orient_exact, std::uint64_t(kCalls));
  EXPECT_EQ(k.insphere_static + k.insphere_semistatic + k.insphere_exact, std::uint64_t(kCalls));
  EXPECT_GT(k.orient_static, std::uint64_t(kCalls * 0.99));
  EXPECT_GT(k.insphere_static, std::uint64_t(kCalls * 0.95));
}

TEST(StaticFilter, NoBoxNeverUsesStaticStage) {
  Gen g(406);
  Predicates pred(nullptr, nullptr);
  reset_predicate_counts();
  for (int i = 0; i < 1000; ++i) {
    Tuple t = g.random_tuple();
    pred.orient3d(t.p[0].data(), t.p[1].data(), t.p[2].data(), t.p[3].data());
    pred.insphere_exact(t.p[0].data(), t.p[1].data(), t.p[2].data(), t.p[3].data(), t.p[4].data());
  }
  PredicateCounts k = predicate_counts();
  EXPECT_EQ(k.orient_static, 0u);
  EXPECT_EQ(k.insphere_static, 0u);
  EXPECT_EQ(k.orient_semistatic + k.orient_exact, 1000u);
}

}  // namespace
}  // namespace dt3::test
