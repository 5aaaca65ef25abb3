// cover_checks.cpp - the probe that turns the local checks into "the tets cover the hull once".
//
// The probe o lies strictly inside the first positive tet t = (v0, v1, v2, v3). Then: (1) o
// must lie in the closure of no other tet, so the tets cover o exactly once and the hull
// surface winds once around o; (2) o must lie strictly on the inner side of every hull facet.
// See verify.cpp for why these, with the local checks, suffice.
//
// o is symbolic: o = v0 + e1 (v1 - v0) + e2 (v2 - v0) + e3 (v3 - v0) with 1 >> e1 >> e2 >> e3 > 0
// infinitesimal, a real point strictly inside t. orient3d is affine in each argument, so with o
// in one slot its value is (1 - e1 - e2 - e3) S0 + e1 S1 + e2 S2 + e3 S3, Si the value with vi
// in that slot: its sign is the first nonzero sign of S0, S1, S2, S3, exact orient3d of input
// points only. A constructed point (the rounded centroid) need not exist: when the points are
// one ulp apart, as in a lattice of adjacent doubles, no double lies strictly inside any tet.
#include <algorithm>

#include "verify/stages.hpp"

namespace dt3::verifier {

namespace {

// The corners of the probe's tet, v0 first (o is infinitesimally close to v0).
struct Probe {
  const double* corner[4];
};

// Sign of orient3d(q) with the probe in place of q[slot].
Sign orient_with_probe(const VerifyContext& ctx, const double* const q_in[4], int slot,
                       const Probe& o) {
  const double* q[4] = {q_in[0], q_in[1], q_in[2], q_in[3]};
  for (const double* c : o.corner) {
    q[slot] = c;
    const Sign s = ctx.pred.orient3d(q[0], q[1], q[2], q[3]);
    if (s != Sign::kZero) return s;
  }
  return Sign::kZero;
}

// Signs of orient3d with o in place of each corner: all positive iff o is strictly inside a
// positive tet, all non-negative iff o is in its closure.
bool inside(const VerifyContext& ctx, const std::uint32_t* v, const Probe& o, bool strictly) {
  const double* p[4] = {ctx.point(v[0]), ctx.point(v[1]), ctx.point(v[2]), ctx.point(v[3])};
  for (int j = 0; j < 4; ++j) {
    const Sign s = orient_with_probe(ctx, p, j, o);
    if (s == Sign::kNegative || (strictly && s == Sign::kZero)) return false;
  }
  return true;
}

// A cheap filter: o is within an infinitesimal of v0, so a tet whose closed box misses v0
// cannot hold o.
bool in_box(const VerifyContext& ctx, const std::uint32_t* v, const Probe& o) {
  for (int i = 0; i < 3; ++i) {
    double lo = ctx.point(v[0])[i], hi = lo;
    for (int k = 1; k < 4; ++k) {
      lo = std::min(lo, ctx.point(v[k])[i]);
      hi = std::max(hi, ctx.point(v[k])[i]);
    }
    if (o.corner[0][i] < lo || o.corner[0][i] > hi) return false;
  }
  return true;
}

// Index of the probe's tet (the first positive one), or ctx.m when there is none.
std::size_t find_probe(const VerifyContext& ctx, Probe& o) {
  for (std::size_t t = 0; t < ctx.m; ++t) {
    if (ctx.state[t] != kTetPositive) continue;
    for (int k = 0; k < 4; ++k) o.corner[k] = ctx.point(ctx.tet(t)[k]);
    return t;
  }
  return ctx.m;
}

std::size_t count_covering(const VerifyContext& ctx, const Probe& o, std::size_t probe,
                           ProblemList& problems) {
  std::size_t covering = 0;
  const long long m = static_cast<long long>(ctx.m);
#pragma omp parallel num_threads(ctx.threads) reduction(+ : covering)
  {
    ProblemList local(problems.keep());
#pragma omp for schedule(static, 8192) nowait
    for (long long t = 0; t < m; ++t) {
      if (ctx.state[t] != kTetPositive || !in_box(ctx, ctx.tet(t), o)) continue;
      if (!inside(ctx, ctx.tet(t), o, false)) continue;
      ++covering;
      if (static_cast<std::size_t>(t) != probe) {
        local.add({ProblemKind::kProbeCovered, static_cast<std::uint64_t>(t), probe, {}, 0});
      }
    }
#pragma omp critical(dt3_verify_problems)
    problems.absorb(local);
  }
  return covering;
}

std::size_t count_facing_away(const VerifyContext& ctx, const std::vector<std::uint32_t>& refs,
                              const Probe& o, ProblemList& problems) {
  std::size_t away = 0;
  const long long h = static_cast<long long>(refs.size());
#pragma omp parallel num_threads(ctx.threads) reduction(+ : away)
  {
    ProblemList local(problems.keep());
#pragma omp for schedule(static, 4096) nowait
    for (long long i = 0; i < h; ++i) {
      std::uint32_t f[3];
      ctx.facet(refs[i], f);
      const double* q[4] = {ctx.point(f[0]), ctx.point(f[1]), ctx.point(f[2]), nullptr};
      if (orient_with_probe(ctx, q, 3, o) == Sign::kPositive) {
        continue;
      }
      ++away;
      local.add(
          {ProblemKind::kHullFacingAway, refs[i] >> 2, Problem::kNone, {f[0], f[1], f[2]}, 0});
    }
#pragma omp critical(dt3_verify_problems)
    problems.absorb(local);
  }
  return away;
}

}  // namespace

void check_cover(const VerifyContext& ctx, const std::vector<std::uint32_t>& hull_refs,
                 VerifyReport& report, ProblemList& problems) {
  Probe o{};
  const std::size_t probe = find_probe(ctx, o);
  report.probe_found = probe < ctx.m;
  if (!report.probe_found) {
    problems.add({ProblemKind::kNoProbe, 0, Problem::kNone, {}, 0});
    return;
  }
  report.tets_covering_probe = count_covering(ctx, o, probe, problems);
  report.hull_facets_not_facing_probe = count_facing_away(ctx, hull_refs, o, problems);
}

}  // namespace dt3::verifier
