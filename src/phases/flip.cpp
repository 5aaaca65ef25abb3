// flip.cpp - the flipping phase: passes of parallel 2-3, 3-2 (and the rare 4-4) flips until
// none applies.
//
// Invariants: the mesh stays valid and every real tet positive. Per-thread local flipping
// (flip_local.cpp) runs first; these passes finish what it left: flips that span two
// threads' ranges, and facets that could not flip yet. A pass tests the masked facets of each
// active tet; the first locally non-Delaunay facet that can flip makes the tet a candidate.
// Candidates that touch a common tet are settled by a vote: each writes its id (its index in
// the active list) as an atomic min into every tet it touches (in the insertion's vote array,
// which holds nothing between rounds) and goes ahead only if it holds all of them; losers are
// tested again next pass. Facets that are non-Delaunay but cannot
// flip are kept in s.suspects for the repair. No point moves during the passes: at the end,
// every pending point whose tet was rewritten walks to the tet that now holds it.
#include <algorithm>

#include "parallel/memory.hpp"
#include "phases/conflict.hpp"
#include "phases/flip_kernels.hpp"
#include "phases/flip_local.hpp"
#include "phases/state.hpp"

namespace dt3 {

namespace flip_impl {

enum Outcome : std::uint8_t { kDrop = 0, kWin = 1, kLose = 2, kStuckOut = 3 };

}  // namespace flip_impl

using namespace flip_impl;

// Below this many active tets (early rounds) the vote passes alone are cheap enough.
constexpr std::size_t kLocalFlipMin = 4096;

// The flip phase's working lists, kept across passes and rounds so that none allocates anew.
struct FlipWork {
  std::vector<FlipPlan> plans;
  std::vector<std::uint8_t> outcome;
  std::vector<std::uint32_t> winners, fresh_index, made_index, scan;
  std::vector<TetId> fresh, stuck, dead;
  ActiveSet next;
  std::vector<Executed> done;
};

void FlipWorkDeleter::operator()(FlipWork* w) const { delete w; }

namespace {

void decide(DelaunayState& s, const ActiveSet& active, FlipWork& w) {
  const std::size_t na = active.tets.size();
  w.plans.resize(na);
  parallel_for(s.rt, na, [&](std::size_t i) {
    if (i + 16 < na) __builtin_prefetch(s.mesh.tet(active.tets[i + 16]));
    w.plans[i] = plan_for(s, active.tets[i], active.masks[i]);
  });
  parallel_for(s.rt, na, [&](std::size_t i) {
    TetId tt[4];
    if (!flips(w.plans[i].kind)) return;
    for (int j = 0, k = touched_tets(w.plans[i], tt); j < k; ++j)
      std::atomic_ref<std::uint64_t>(s.vote[tt[j]]).store(~std::uint64_t{0}, std::memory_order_relaxed);
  });
  parallel_for(s.rt, na, [&](std::size_t i) {
    TetId tt[4];
    if (!flips(w.plans[i].kind)) return;
    for (int j = 0, k = touched_tets(w.plans[i], tt); j < k; ++j)
      atomic_min(s.vote[tt[j]], static_cast<std::uint64_t>(i));
  });
  w.outcome.resize(na);
  parallel_for(s.rt, na, [&](std::size_t i) {
    const FlipPlan& p = w.plans[i];
    if (p.kind == kStuck) return void(w.outcome[i] = kStuckOut);
    if (p.kind == kNone) return void(w.outcome[i] = kDrop);
    TetId tt[4];
    bool won = true;
    for (int j = 0, k = touched_tets(p, tt); j < k; ++j) won &= s.vote[tt[j]] == i;
    w.outcome[i] = won ? kWin : kLose;
  });
  w.winners.clear();
  compact(s.rt, na, [&](std::size_t i) { return w.outcome[i] == kWin; },
          [&](std::size_t i) { return static_cast<std::uint32_t>(i); }, w.winners, w.scan);
  compact(s.rt, na, [&](std::size_t i) { return w.outcome[i] == kStuckOut; },
          [&](std::size_t i) { return active.tets[i]; }, w.stuck, w.scan);
}

// Runs this pass's winning flips: slots, phase A (write), phase B (relink), retirement of the
// consumed third tet of each 3-2. The next pass tests the made tets and the losers whose tets
// no flip consumed (a consumed tet's outer facets are among the made tets' masks).
void execute(DelaunayState& s, const ActiveSet& active, std::uint8_t epoch, FlipWork& w,
             RoundStats& stats) {
  const std::size_t nw = w.winners.size();
  std::size_t n23 = exclusive_scan(
      s.rt, nw, [&](std::size_t j) { return w.plans[w.winners[j]].kind == k23 ? 1u : 0u; },
      w.fresh_index);
  s.allocate(n23, w.fresh);
  grow_to(s.flip_epoch, s.mesh.size(), std::uint8_t{0});
  w.done.resize(nw);
  parallel_for(s.rt, nw, [&](std::size_t j) {
    TetId tt[4];
    const FlipPlan& p = w.plans[w.winners[j]];
    for (int k = 0, c = touched_tets(p, tt); k < c; ++k) s.owner[tt[k]] = static_cast<std::int32_t>(j);
  });
  parallel_for(s.rt, nw, [&](std::size_t j) {
    const FlipPlan& p = w.plans[w.winners[j]];
    if (p.kind == k23)
      exec_23(s, p, w.fresh[w.fresh_index[j]], w.done[j]);
    else if (p.kind == k32)
      exec_32(s, p, w.done[j]);
    else
      exec_44(s, p, w.done[j]);
    for (int k = 0; k < w.done[j].count; ++k) s.flip_epoch[w.done[j].made[k]] = epoch;
  });
  parallel_for(s.rt, nw, [&](std::size_t j) { relink(s, w.done, w.done[j]); });
  w.next.tets.clear(), w.next.masks.clear();
  const std::size_t n_made = exclusive_scan(
      s.rt, nw, [&](std::size_t j) { return static_cast<std::uint32_t>(w.done[j].count); },
      w.made_index);
  w.next.tets.resize(n_made), w.next.masks.resize(n_made);
  parallel_for(s.rt, nw, [&](std::size_t j) {
    std::size_t o = w.made_index[j];
    for (int k = 0; k < w.done[j].count; ++k)
      w.next.tets[o + k] = w.done[j].made[k], w.next.masks[o + k] = w.done[j].mask[k];
  });
  const std::size_t na = active.tets.size();
  w.scan.clear();
  std::vector<std::uint32_t> losers;
  compact(s.rt, na,
          [&](std::size_t i) { return w.outcome[i] == kLose && s.owner[active.tets[i]] < 0; },
          [&](std::size_t i) { return static_cast<std::uint32_t>(i); }, losers, w.scan);
  for (std::uint32_t i : losers) w.next.tets.push_back(active.tets[i]), w.next.masks.push_back(active.masks[i]);
  parallel_for(s.rt, nw, [&](std::size_t j) {
    TetId tt[4];
    const FlipPlan& p = w.plans[w.winners[j]];
    for (int k = 0, c = touched_tets(p, tt); k < c; ++k) s.owner[tt[k]] = -1;
    if (p.kind == k32) {  // the dead slot forwards to P, so points in it can walk from there
      s.mesh.kill(p.w);
      s.mesh.tet(p.w)[1] = p.t;
    }
  });
  std::size_t n44 = 0;
  for (std::size_t j = 0; j < nw; ++j) {
    if (w.plans[w.winners[j]].kind == k32) w.dead.push_back(w.plans[w.winners[j]].w);
    n44 += w.plans[w.winners[j]].kind == k44;
  }
  stats.flips23 += n23;
  stats.flips32 += nw - n23 - n44;
  stats.flips44 += n44;
}

// Pending points whose tet a flip rewrote (stamped with this phase's epoch, or dead) walk from
// it, or from the live tet it forwards to, to the tet that now holds them. (An epoch repeats
// after 256 phases: a stale match only costs a walk that stops at once.)
void relocate_pending(DelaunayState& s, std::uint8_t epoch) {
  parallel_for(s.rt, s.pending.size(), [&](std::size_t i) {
    VertexId v = s.pending[i];
    TetId t = s.loc[v];
    if (s.flip_epoch[t] != epoch && !s.mesh.is_dead(t)) return;
    while (s.mesh.is_dead(t)) t = s.mesh.vertex(t, 1);
    bool boundary = false;
    s.loc[v] = locate(s, &t, 1, s.point(v), &boundary);
    s.nonstrict[v] = boundary;
  });
}

}  // namespace

void flip_phase(DelaunayState& s, ActiveSet& active, RoundStats& stats) {
  if (!s.flip_work) s.flip_work.reset(new FlipWork);
  FlipWork& w = *s.flip_work;
  w.stuck.clear(), w.dead.clear();
  bool retried_stuck = false;
  const std::uint8_t epoch = static_cast<std::uint8_t>(++s.flip_phases);
  grow_to(s.flip_epoch, s.mesh.size(), std::uint8_t{0});
  if (active.split_entries >= kLocalFlipMin)
    flip_locally(s, active, epoch, stats, w.dead);
  while (!active.tets.empty() || (!w.stuck.empty() && !retried_stuck)) {
    if (active.tets.empty()) {  // neighbours' flips may have made stuck facets flippable
      std::sort(w.stuck.begin(), w.stuck.end());
      w.stuck.erase(std::unique(w.stuck.begin(), w.stuck.end()), w.stuck.end());
      active.tets.swap(w.stuck);
      active.masks.assign(active.tets.size(), 15);
      w.stuck.clear();
      retried_stuck = true;
    }
    grow_to(s.vote, s.mesh.size(), std::uint64_t{0});
    decide(s, active, w);
    ++stats.flip_passes;
    if (w.winners.empty()) {
      ActiveSet losers;
      for (std::size_t i = 0; i < active.tets.size(); ++i)
        if (w.outcome[i] == kLose) losers.tets.push_back(active.tets[i]), losers.masks.push_back(active.masks[i]);
      active = std::move(losers);
      continue;
    }
    retried_stuck = false;
    execute(s, active, epoch, w, stats);
    std::swap(active, w.next);
  }
  relocate_pending(s, epoch);
  s.free_slots.insert(s.free_slots.end(), w.dead.begin(), w.dead.end());
  s.suspects.insert(s.suspects.end(), w.stuck.begin(), w.stuck.end());
}

}  // namespace dt3
