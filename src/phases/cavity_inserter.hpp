// cavity_inserter.hpp - one thread's Bowyer-Watson insertion inside its share of the
// vertices, for the cavity kernel (cavity_parallel.cpp has the passes and the argument why
// threads never touch a common tet).
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "phases/state.hpp"

namespace dt3::cavity {

constexpr TetId kNoTet = 0xFFFFFFFFu;
constexpr TetId kNoStart = 0xFFFFFFFEu;  // a point's start during a pass: no owned tet (> kMaxTets)
static_assert(kNoStart > kMaxTets && kNoStart != kInserted);
constexpr VertexId kInCavity = 0xFFFFFFFDu;  // vertex 0 of a tet in the cavity being built
static_assert(kInCavity > kMaxVertices && kInCavity != kDeadVertex && kInCavity != kGhostVertex);
// Slots given to a run or a slab beyond its points' share at the batch's rate. Those not used
// stay dead but faulted in; a run that runs short leaves its last points to the next pass.
// 4096 -> 1024: 1M uniform peak 249.54 -> 249.22 MB; the slab pass's counts within 0.1%, the
// serial pass's within 3% (uniform 4583 -> 4571, Gaussian 6940 -> 6988, sphere 2070 -> 2012).
constexpr std::size_t kMargin = 1024;

// A thread's share of the vertices (the infinite vertex is in every share): a run of ids.
struct Range {
  VertexId lo, hi;
  bool has(VertexId v) const { return v == kGhostVertex || (v >= lo && v < hi); }
};

// ... or a slab lo <= x[axis] < hi, for the second pass over the points a run's border
// stopped: they lie along that border, and slabs across it cut it into pieces.
struct Slab {
  const double* pts;
  int axis;
  double lo, hi;
  bool has(VertexId v) const {
    if (v == kGhostVertex) return true;
    const double x = pts[3 * std::size_t{v} + axis];
    return x >= lo && x < hi;
  }
};

// Slots [lo, hi) of a batch's slot sequence: the dead slots it was given, then fresh ones
// from `fresh` on (one contiguous block, so no list of them is ever built), or n_fresh from
// `fresh` and the rest from fresh2 on (the last batch's second step: what a run's first
// step left of its block, then a block of its own; listed, they were 4 bytes a slot alive
// at the peak: 21-52K slots a run at 1M points, 0.2-0.4 MB on two threads).
struct SlotBlock {
  static constexpr std::size_t kOneRun = ~std::size_t{0};
  const TetId* given;
  std::size_t n_given;
  TetId fresh;
  std::size_t lo, hi;
  std::size_t n_fresh = kOneRun;
  TetId fresh2 = 0;
  std::size_t size() const { return hi - lo; }
  TetId at(std::size_t j) const {
    if (j < n_given) return given[j];
    const std::size_t f = j - n_given;
    return f < n_fresh ? fresh + static_cast<TetId>(f) : fresh2 + static_cast<TetId>(f - n_fresh);
  }
  // The block of the fresh slots from the f-th fresh one on, after `listed` listed ones.
  SlotBlock fresh_from(std::size_t f, const TetId* list, std::size_t listed, std::size_t count) const {
    SlotBlock b{list, listed, 0, 0, listed + count};
    if (f < n_fresh) {
      b.fresh = fresh + static_cast<TetId>(f);
      b.n_fresh = n_fresh == kOneRun ? kOneRun : n_fresh - f;
      b.fresh2 = fresh2;
    } else {
      b.fresh = fresh2 + static_cast<TetId>(f - n_fresh);
    }
    return b;
  }
  // Appends the slots to out (which must not hold `given`).
  void list_into(std::vector<TetId>& out) const {
    for (std::size_t j = lo; j < hi; ++j) out.push_back(at(j));
  }
};

// The slot sequence for `need` new tets, cut into parts: first the dead slots on the free
// list (handed over in `given`), then a fresh block at the end of the mesh.
SlotBlock take_slots(DelaunayState& s, std::size_t need, std::vector<TetId>& given);

// The slots of `left` (a run's unused block), topped up to `need` from the free list and the
// mesh's end when it holds fewer (the run used more per point than the batch's rate): a block
// whose listed part (`list`, which must outlive it) is what `left` had listed, then the
// top-up; its fresh part is left's.
SlotBlock topped_up(DelaunayState& s, const SlotBlock& left, std::size_t need, std::vector<TetId>& list);

// The slots of `a`, then those of `b` (each of one fresh run: parts of a batch's sequence),
// as one block: their listed slots in `list` (which must outlive it), their fresh ones kept
// as the block's two runs.
SlotBlock joined_slots(const SlotBlock& a, const SlotBlock& b, std::vector<TetId>& list);

// One per thread. Cache-line aligned: its members change at every insertion, and two of them
// side by side in a vector shared a line (measured: 1M, 2 threads, 2.50 -> 2.15 s insertion).
template <class Share>
class alignas(64) CavityInserter {
 public:
  CavityInserter(DelaunayState& s, Share r, SlotBlock slots)
      : s_(s), range_(r), slots_(slots), next_(slots.lo) {}

  bool owns(TetId t) const {
    const VertexId* v = s_.mesh.tet(t);
    return range_.has(v[0]) && range_.has(v[1]) && range_.has(v[2]) && range_.has(v[3]);
  }
  // t if it is a live tet this thread owns, else kNoStart: a pass's starts, checked before
  // any thread writes (another may rewrite a tet this one does not own).
  TetId owned_start(TetId t) const {
    return t < s_.mesh.size() && !s_.mesh.is_dead(t) && owns(t) ? t : kNoStart;
  }

  // Inserts v, walking from the hint or else from `start` (an owned tet, or kNoTet); false
  // (and nothing written) when the walks or the cavity leave the range, or slots run out.
  bool insert(VertexId v, TetId start);

  // Slots not used: dead, for the serial pass and later batches.
  void release(std::vector<TetId>& out) const {
    reserve_more(out, free_.size() + (slots_.hi - next_));
    release_freed(out);
    unused_block().list_into(out);
  }
  // ... in two parts, for a later pass that takes the block's rest as its own slots (so the
  // rest is never listed): the slots its cavities freed, and the block from the first unused.
  void release_freed(std::vector<TetId>& out) const { out.insert(out.end(), free_.begin(), free_.end()); }
  SlotBlock unused_block() const {
    SlotBlock b = slots_;
    b.lo = next_;
    return b;
  }

  const Share& range() const { return range_; }
  TetId hint = kNoTet;  // an owned live tet near the last insertion
  std::size_t sorted = 0;  // cavities paired by link_by_sort

 private:
  TetId walk(TetId t, const double* q) const;
  bool grow(TetId start, const double* q);
  void unmark();
  bool conflict(TetId u, const double* q) const;
  // The new tets go into fresh slots (the cavity's are freed only after), so all nb are needed.
  bool have_slots() const { return free_.size() + (slots_.hi - next_) >= n_bnd_; }
  TetId take_slot() {
    if (!free_.empty()) {
      TetId t = free_.back();
      free_.pop_back();
      return t;
    }
    return slots_.at(next_++);
  }
  void fill(VertexId v);
  bool make_tets(VertexId v);
  void link_by_ids(std::size_t nb);
  void link_by_sort(std::size_t nb);

  // Local ids of boundary vertices, 1..kIds-1. 64: a table of 16 KB (with 128, 64 KB, and
  // four inserters are alive in the slab pass, at the peak); of 1M points on a sphere shell,
  // 56 cavities then take link_by_sort(), none of the other distributions' or a 64^3 lattice's.
  static constexpr std::size_t kIds = 64;
  std::vector<FacetRef> pairs_ = std::vector<FacetRef>(kIds * kIds, kNoFacet);
  std::array<VertexId, kIds> named_;  // the vertices with an id, n_named_ of them
  std::size_t n_named_ = 0;
  std::vector<std::uint32_t> made_ids_;  // per new tet: its boundary facet's ids c0, c1, c2 (bytes)
  std::vector<std::pair<std::uint64_t, FacetRef>> edges_;

  DelaunayState& s_;
  Share range_;
  SlotBlock slots_;
  std::size_t next_;
  std::vector<TetId> free_, made_;
  // The cavity of the last grow(): its tets (cav_, see there) with the vertex 0 each had
  // while kInCavity held its place (saved_), and its boundary facets (bnd_), n_cav_ and n_bnd_
  // of each (the buffers are longer).
  std::vector<FacetRef> cav_;
  std::vector<VertexId> saved_;
  std::vector<FacetRef> bnd_;
  std::vector<VertexId> bnd_v0_;  // per boundary facet: its cavity tet's vertex 0 (saved_)
  std::size_t n_cav_ = 0, n_bnd_ = 0;
};


extern template class CavityInserter<Range>;
extern template class CavityInserter<Slab>;

}  // namespace dt3::cavity
