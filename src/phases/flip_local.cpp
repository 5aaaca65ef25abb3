// flip_local.cpp - per-thread local flipping: each thread flips, depth first, inside the part
// of the mesh that only it can touch, with no votes and no atomics.
//
// Ranges: the points are in space-filling-curve order, and the round's splits are listed in
// that order, so cutting the list of split tets into one chunk per thread cuts the vertex ids
// into ranges [lo_k, hi_k) that are compact in space. Thread k takes a flip only when all of
// its five vertices (six for a 4-4) lie in its range (the infinite vertex counts as in every
// range).
//
// Why no two threads race: every tet a flip of thread k reads or writes - the consumed tets,
// the tet across the tested facet, and the outer neighbours whose back links it writes -
// shares a facet with a tet whose vertices all lie in range k, so it has at least three
// vertices in range k (counting the infinite vertex). No tet has three vertices in two
// disjoint ranges (it would need five, or four real ones with the infinite vertex among
// them), so no tet is touched by two threads.
//
// Invariants: the mesh stays valid after every flip (each flip is written and relinked at
// once). Fresh slots for 2-3 flips come from the slots this thread's 3-2 flips killed (most
// recent first, so near the current work) and then from a private block; a dead slot keeps
// a forward link to a live tet made by the flip that killed it, for the relocation walk.
#include "phases/flip_local.hpp"

#include "phases/flip_kernels.hpp"
#include "parallel/memory.hpp"

namespace dt3 {

namespace {

using namespace flip_impl;

struct Range {
  VertexId lo, hi;
  bool has(VertexId v) const { return v == kGhostVertex || (v >= lo && v < hi); }
};

class LocalFlipper {
 public:
  LocalFlipper(DelaunayState& s, Range r, TetId block_begin, TetId block_end, std::uint8_t epoch)
      : s_(s), range_(r), next_(block_begin), end_(block_end), epoch_(epoch) {}

  // Flips depth first from each tet of a[begin, end), then retries the facets that could not
  // flip (most become Delaunay or flippable once their neighbours have flipped) while that
  // makes progress; what is still stuck goes to the vote passes.
  void run(const ActiveSet& a, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) drain({a.tets[i], a.masks[i]});
    for (int sweep = 0; sweep < 8 && !stuck_.empty(); ++sweep) {
      std::vector<Entry> retry;
      retry.swap(stuck_);
      const std::size_t flips = n23 + n32 + n44;
      for (const Entry& e : retry) drain(e);
      if (n23 + n32 + n44 == flips) break;
    }
    for (const Entry& e : stuck_) defer(e.t, e.mask);
  }

  // Unused slots: killed and not reused, and the rest of the private block.
  void release(std::vector<TetId>& out) const {
    out.insert(out.end(), free_.begin(), free_.end());
    for (TetId t = next_; t < end_; ++t) out.push_back(t);
  }

  ActiveSet left;
  std::size_t n23 = 0, n32 = 0, n44 = 0;

 private:
  struct Entry {
    TetId t;
    std::uint8_t mask;
  };

  bool owns(TetId t) const {
    const VertexId* v = s_.mesh.tet(t);
    return range_.has(v[0]) && range_.has(v[1]) && range_.has(v[2]) && range_.has(v[3]);
  }

  bool take_slot(TetId& out) {
    if (!free_.empty()) {
      out = free_.back();
      free_.pop_back();
      return true;
    }
    if (next_ == end_) return false;
    out = next_++;
    return true;
  }

  void defer(TetId t, unsigned mask) {
    left.tets.push_back(t);
    left.masks.push_back(static_cast<std::uint8_t>(mask));
  }

  void drain(Entry first) {
    stack_.push_back(first);
    while (!stack_.empty()) {
      Entry e = stack_.back();
      stack_.pop_back();
      step(e.t, e.mask);
    }
  }

  void step(TetId t, unsigned mask);
  void relink_local(const Executed& ex);

  DelaunayState& s_;
  Range range_;
  TetId next_, end_;
  std::uint8_t epoch_;
  std::vector<Entry> stack_, stuck_;
  std::vector<TetId> free_;
};

// Tests the masked facets of t; takes the first flip it can, else defers what it cannot.
void LocalFlipper::step(TetId t, unsigned mask) {
  TetMesh& m = s_.mesh;
  if (m.is_dead(t)) return;
  if (!owns(t)) return defer(t, mask);
  for (int f = 0; f < 4; ++f) {
    if (!(mask >> f & 1u)) continue;
    FlipPlan p = plan_facet(s_, t, f);
    if (p.kind == kNone) continue;
    FacetRef r = m.neighbor(t, f);
    TetId fresh = 0;
    if (p.kind == kStuck) {
      stuck_.push_back({t, static_cast<std::uint8_t>(1u << f)});
      continue;
    }
    // A 4-4 also reads and writes w1 and w2, whose fourth vertex is g.
    bool mine = range_.has(m.vertex(ref_tet(r), ref_facet(r))) &&
                (p.kind != k44 || owns(p.w));
    if (!mine || (p.kind == k23 && !take_slot(fresh))) {
      defer(t, 1u << f);
      continue;
    }
    Executed ex;
    if (p.kind == k23) {
      exec_23(s_, p, fresh, ex);
      ++n23;
    } else if (p.kind == k44) {
      exec_44(s_, p, ex);
      ++n44;
    } else {
      exec_32(s_, p, ex);
      m.kill(p.w);
      m.tet(p.w)[1] = p.t;  // forward, for points located in w
      free_.push_back(p.w);
      ++n32;
    }
    relink_local(ex);
    for (int k = 0; k < ex.count; ++k) {
      s_.flip_epoch[ex.made[k]] = epoch_;
      stack_.push_back({ex.made[k], ex.mask[k]});
    }
    return;  // t's slot holds a made tet now, and it is on the stack
  }
}

// flip_impl::relink without the owner lookup: nothing else flips beside this flip, so every
// outer neighbour simply gets its back link.
void LocalFlipper::relink_local(const Executed& ex) {
  TetMesh& m = s_.mesh;
  for (int i = 0; i < ex.count; ++i)
    for (int f = 0; f < 4; ++f) {
      FacetRef mine = make_ref(ex.made[i], f);
      FacetRef r = m.link_at(mine);
      if (!ex.made_here(ref_tet(r))) m.link_at(r) = mine;
    }
}

// Chunk k of the active list starts at a split boundary; its first split's point opens
// range k. Entry 4w+i is child i of split w, which holds that split's point in slot i.
std::vector<std::size_t> chunk_starts(const ActiveSet& a, int threads) {
  const std::size_t splits = a.split_entries / 4;
  std::vector<std::size_t> b(threads + 1);
  for (int k = 0; k <= threads; ++k) b[k] = 4 * (splits * k / threads);
  return b;
}

}  // namespace

void flip_locally(DelaunayState& s, ActiveSet& active, std::uint8_t epoch, RoundStats& stats,
                  std::vector<TetId>& dead) {
  const int threads = s.rt.threads;
  std::vector<std::size_t> b = chunk_starts(active, threads);
  std::vector<Range> ranges(threads);
  for (int k = 0; k < threads; ++k) {
    ranges[k].lo = k == 0 ? 0 : s.mesh.vertex(active.tets[b[k]], 0 + (b[k] & 3));
    ranges[k].hi = 0xFFFFFFF0u;
    if (k > 0) ranges[k - 1].hi = ranges[k].lo;
  }
  // Private blocks of fresh slots: a 2-3 adds one tet, a 3-2 frees one; about one spare slot
  // per active tet is plenty (a thread out of slots defers the rest to the vote passes).
  const TetId first = static_cast<TetId>(s.mesh.size());
  std::vector<TetId> block(threads + 1, first);
  for (int k = 0; k < threads; ++k) block[k + 1] = block[k] + static_cast<TetId>(b[k + 1] - b[k] + 1024);
  s.grow(block[threads] - first);
  grow_to(s.flip_epoch, s.mesh.size(), std::uint8_t{0});
  std::vector<LocalFlipper> flippers;
  flippers.reserve(threads);
  for (int k = 0; k < threads; ++k) flippers.emplace_back(s, ranges[k], block[k], block[k + 1], epoch);
  parallel_tasks(s.rt, threads, [&](int k) { flippers[k].run(active, b[k], b[k + 1]); });
  ActiveSet left;  // the entries after the splits (hull insertions) go to the vote passes
  left.tets.assign(active.tets.begin() + b[threads], active.tets.end());
  left.masks.assign(active.masks.begin() + b[threads], active.masks.end());
  for (auto& fl : flippers) {
    left.tets.insert(left.tets.end(), fl.left.tets.begin(), fl.left.tets.end());
    left.masks.insert(left.masks.end(), fl.left.masks.begin(), fl.left.masks.end());
    fl.release(dead);
    stats.flips23 += fl.n23;
    stats.flips32 += fl.n32;
    stats.flips44 += fl.n44;
  }
  active = std::move(left);
}

}  // namespace dt3
