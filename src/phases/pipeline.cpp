// pipeline.cpp - triangulate(): set-up, the first batch by cavity insertion, rounds of
// insertion and flipping, repair, the cavity fallback for boundary points, output.
//
// Invariants between phases: the mesh is valid (check_mesh) with every real tet positive.
// After the rounds every pending point lies on the boundary of its tet; after the repair the
// mesh is the perturbed Delaunay triangulation of the inserted points; after the fallback, of
// all distinct points.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <optional>

#include "dt3/error.hpp"
#include "dt3/triangulate.hpp"
#include "mesh/tet_order.hpp"
#include "parallel/memory.hpp"
#include "phases/batches.hpp"
#include "phases/cavity_parallel.hpp"
#include "phases/conflict.hpp"
#include "phases/memory_budget.hpp"
#include "phases/output.hpp"
#include "phases/repair.hpp"
#include "phases/state.hpp"

namespace dt3 {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

#ifdef NDEBUG
constexpr bool kDebugBuild = false;
#else
constexpr bool kDebugBuild = true;
#endif

// The invariant check runs when asked, and always in debug builds.
void check(const DelaunayState& s, const Options& opt, const char* phase) {
  if (!opt.check && !kDebugBuild) return;
  std::string why = check_mesh(s.mesh, s.pts.data());
  if (!why.empty()) throw Error(ErrorCode::kInternal, std::string("after ") + phase + ": " + why);
}

int thread_count(const Options& opt) {
  if (opt.threads < 0 || opt.threads > 1024)
    throw Error(ErrorCode::kUsage,
                "thread count " + std::to_string(opt.threads) + " is outside 0..1024 (0 = all cores)");
  return opt.threads == 0 ? std::max(1, omp_get_max_threads()) : opt.threads;
}

// Counts the distinct non-Delaunay facets among the suspects and their distinct vertices.
void count_bad(const DelaunayState& s, Stats& st) {
  std::vector<FacetRef> facets;
  std::vector<VertexId> verts;
  for (TetId t : s.suspects) {
    if (t >= s.mesh.size() || s.mesh.is_dead(t)) continue;
    for (int f = 0; f < 4; ++f) {
      if (facet_is_delaunay(s.mesh, s.pts.data(), s.pred, t, f)) continue;
      FacetRef r = make_ref(t, f), o = s.mesh.neighbor(t, f);
      facets.push_back(std::min(r, o));
      for (int k = 0; k < 4; ++k) {
        verts.push_back(s.mesh.vertex(t, k));
        verts.push_back(s.mesh.vertex(ref_tet(o), k));
      }
    }
  }
  std::sort(facets.begin(), facets.end());
  st.nondelaunay_facets_after_flip = std::unique(facets.begin(), facets.end()) - facets.begin();
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  if (!verts.empty() && verts.back() == kGhostVertex) verts.pop_back();
  st.nondelaunay_points_after_flip = verts.size();
}

// Renumbers the tets for locality (mesh/tet_order.hpp) and carries over the tet ids the
// state holds: each pending point's tet and the suspects. Dead slots are gone afterwards.
void reorder(DelaunayState& s) {
  std::vector<TetId> new_id;
  sort_tets_by_vertex(s.rt, s.mesh, new_id);
  parallel_for(s.rt, s.pending.size(), [&](std::size_t i) {
    VertexId v = s.pending[i];
    s.loc[v] = new_id[s.loc[v]];
  });
  std::vector<TetId> kept;
  for (TetId t : s.suspects)
    if (t < new_id.size() && new_id[t] != kNoTet) kept.push_back(new_id[t]);
  s.suspects.swap(kept);
  s.free_slots.clear();
}

void rounds(DelaunayState& s, const Options& opt, Stats& st) {
  ActiveSet touched;
  std::size_t sorted_at = 0;  // mesh size at the last renumbering
  // A renumbering needs a second record buffer for a moment, so a late one set the peak of
  // the whole run (at 1M points: 765 MB, at 5.9M of 6.8M tets). Measured back to back, the
  // run was no slower without it (the rounds left insert few points), so renumbering stops
  // at 3/4 of the expected final size (about 6.8 tets per point, ghosts included).
  const std::size_t late = s.vertices() * 51 / 10;
  // With more than one batch, the first (a few thousand points, the hull seeds among them)
  // goes in one by one into its cavity: the mesh is a single tetrahedron, so most of these
  // points lie outside the hull, where a round inserts only a few (batches.cpp, hull_seeds).
  // Measured at 1.4M points: 0.05 s for 7,454 points. Smaller inputs (one batch) go through
  // the rounds alone.
  if (s.active_level > 0) {
    auto t0 = Clock::now();
    st.first_batch = insert_remaining(s);
    st.seconds_insert += since(t0);
  }
  for (;;) {
    if (s.mesh.size() >= 65536 && 2 * s.mesh.size() >= 3 * sorted_at && s.mesh.size() < late) {
      auto tr = Clock::now();
      reorder(s);
      sorted_at = s.mesh.size();
      st.seconds_insert += since(tr);
      check(s, opt, "renumbering");
    }
    auto ti = Clock::now();
    std::size_t k = insertion_round(s, touched);
    st.seconds_insert += since(ti);
    if (k == 0) {  // the next batch may hold points that can be inserted
      ti = Clock::now();
      bool more = activate_next_level(s);
      st.seconds_insert += since(ti);
      if (more) continue;
      break;
    }
    check(s, opt, "insertion");
    RoundStats rs;
    rs.inserted = k;
    auto tf = Clock::now();
    flip_phase(s, touched, rs);
    st.seconds_flip += since(tf);
    check(s, opt, "flipping");
    // The next batch joins once this one is nearly in (few pending points per tet); after
    // the flips, so that its points are located in a mesh that is (nearly) Delaunay.
    if (8 * s.pending.size() < s.mesh.size()) {
      auto ta = Clock::now();
      activate_next_level(s);
      st.seconds_insert += since(ta);
    }
    st.flips23 += rs.flips23;
    st.flips32 += rs.flips32;
    st.flips44 += rs.flips44;
    ++st.rounds;
    if (opt.record_rounds) st.per_round.push_back(rs);
  }
}

// The cavity kernel: every batch goes in whole (cavity_parallel.cpp), so the mesh is exactly
// Delaunay after each one and nothing is left for flips or the repair. No renumbering between
// batches: the kernel puts new tets in the slots its last cavity freed or in a fresh block,
// in curve order, so the slots are already in space order (measured without it, interleaved:
// 1M 2.43 -> 2.35 s, 4M 10.2 -> 9.7 s, minimums; and no second record buffer).
void cavity_batches(DelaunayState& s, const Options& opt, Stats& st) {
  auto count = [&](const CavityBatchStats& cb) {
    st.cavity_slab += cb.slab;
    st.cavity_slab_again += cb.slab_again;
    st.cavity_serial += cb.serial;
    st.cavity_sorted += cb.sorted;
  };
  auto t0 = Clock::now();
  // The first batch lies in the first tet and its ghosts, which no run of a parallel pass
  // could own: one run holds everything (insert_remaining(), with a mark per tet and a sort
  // of the boundary edges per cavity, took 0.015-0.020 s for 1M uniform points' 1980).
  st.first_batch = s.pending.size();
  count(insert_batch_by_cavity(s, nullptr, 1));
  st.seconds_insert += since(t0);
  check(s, opt, "first cavity batch");
  while (s.active_level > 0) {
    auto ta = Clock::now();
    // The last batch keeps no list or location per point (batches.hpp).
    std::optional<LastBatch> last = activate_next_cavity_batch(s);
    st.seconds_insert += since(ta);
    auto ti = Clock::now();
    RoundStats rs;
    rs.inserted = last ? last->size() : s.pending.size();
    count(insert_batch_by_cavity(s, last ? &*last : nullptr));
    st.seconds_insert += since(ti);
    check(s, opt, "cavity batch");
    ++st.rounds;
    if (opt.record_rounds) st.per_round.push_back(rs);
  }
}

}  // namespace

Triangulation triangulate(const double* xyz, std::size_t n, const Options& opt) {
  // Index and memory limits before any allocation; allocation failures become kResources.
  if (std::optional<Triangulation> done = guarded_entry(xyz, n, opt)) return std::move(*done);
  auto start = Clock::now();
  Triangulation tri;
  Stats& st = tri.stats;
  DelaunayState s;
  s.rt.threads = thread_count(opt);
  s.rule = opt.rule;
  st.threads = s.rt.threads;
  st.points = n;
  reset_predicate_counts();

  auto t = Clock::now();
  s.flip_scratch = opt.kernel == Kernel::kFlip;  // the cavity kernel keeps nothing per tet
  s.check_cavities = opt.check || kDebugBuild;
  setup_phase(s, xyz, n, tri);
  if (opt.input_done) opt.input_done();  // xyz is not read again
  if (s.flip_scratch) {
    s.vote.assign(s.mesh.size(), 0);
    s.owner.assign(s.mesh.size(), -1);
  }
  st.duplicates = tri.duplicates;
  st.seconds_setup = since(t);
  check(s, opt, "set-up");

  if (opt.kernel == Kernel::kCavity)
    cavity_batches(s, opt, st);
  else
    rounds(s, opt, st);
  count_bad(s, st);

  t = Clock::now();
  RepairStats rep = repair_star_splaying(s.mesh, s.pts.data(), s.pred, s.suspects);
  st.stars_rebuilt = rep.stars_rebuilt;
  st.seconds_repair = since(t);
  check(s, opt, "repair");

  t = Clock::now();
  st.degenerate_inserted = insert_remaining(s);
  st.seconds_degenerate = since(t);
  check(s, opt, "cavity insertion");

  t = Clock::now();
  write_output(s, tri);
  st.tets = tri.size();
  st.seconds_output = since(t);
  PredicateCounts pc = predicate_counts();
  st.orient_static = pc.orient_static, st.orient_semistatic = pc.orient_semistatic;
  st.orient_exact = pc.orient_exact, st.insphere_static = pc.insphere_static;
  st.insphere_semistatic = pc.insphere_semistatic, st.insphere_exact = pc.insphere_exact;
  st.insphere_perturbed = pc.insphere_perturbed;
  st.located_by_walk = s.located_by_walk.load();
  st.located_by_scan = s.located_by_scan.load();
  st.seconds_total = since(start);
  st.peak_rss_bytes = peak_rss_bytes();
  return tri;
}

}  // namespace dt3
