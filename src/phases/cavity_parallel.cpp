// cavity_parallel.cpp - the cavity kernel: each batch goes in by Bowyer-Watson insertion, in
// parallel over ranges of vertex ids, then one by one for the points whose cavity crossed a
// range's border.
//
// Invariants: the mesh is the perturbed Delaunay triangulation of the inserted vertices at
// the start and end of every batch (so no flip and no repair is ever needed), and valid after
// every single insertion.
//
// Ranges are those of the local flipper (flip_local.cpp): the batch's points are in curve
// order, cut into one run per thread, and thread k owns a tet when all its vertices lie in
// [lo_k, hi_k) (the infinite vertex counts as in every range). A thread inserts a point only
// if every tet in conflict with it is owned; it reads only owned tets and tets that share a
// facet with one (at least three vertices in its range), and it writes only owned tets, the
// new ones (all owned) and the back links of the cavity's outer neighbours. No tet has three
// vertices in two ranges, so no two threads touch a common tet. Conflicts never reach past an
// owned region unseen: the conflict region of a point is connected, so a thread that meets a
// conflicting tet it does not own stops there and leaves the point for the serial pass,
// having written nothing. Inserting two points in disjoint owned regions at once is the same
// as inserting them one after the other, so each batch ends exactly Delaunay.
//
//        cavity (tets whose circumsphere holds v)        new tets: one per boundary facet
//            b ------- c                                     b ------- c
//           / \  t1   / \                                   / \       / \
//          /   \     /   \           ------->              /   \  v  /   \
//         a --- d ----- e                                 a --- d ----- e
//   boundary facet (a,b,d) of t1 -> tet (a,b,d) + v; its neighbour across it is kept.
#include "phases/cavity_parallel.hpp"

#include <algorithm>
#include <utility>

#include "dt3/error.hpp"
#include "phases/conflict.hpp"

namespace dt3 {

namespace {

constexpr TetId kNoTet = 0xFFFFFFFFu;
constexpr std::size_t kMargin = 4096;

// kOtherTwo[f][g]: the two local vertices other than f and g (f != g).
constexpr int kOtherTwo[4][4][2] = {
    {{0, 0}, {2, 3}, {1, 3}, {1, 2}},
    {{2, 3}, {0, 0}, {0, 3}, {0, 2}},
    {{1, 3}, {0, 3}, {0, 0}, {0, 1}},
    {{1, 2}, {0, 2}, {0, 1}, {0, 0}}};

struct Range {
  VertexId lo, hi;
  bool has(VertexId v) const { return v == kGhostVertex || (v >= lo && v < hi); }
};

class CavityInserter {
 public:
  CavityInserter(DelaunayState& s, Range r, const TetId* slots, std::size_t n)
      : s_(s), range_(r), slots_(slots), n_slots_(n) {}

  bool owns(TetId t) const {
    const VertexId* v = s_.mesh.tet(t);
    return range_.has(v[0]) && range_.has(v[1]) && range_.has(v[2]) && range_.has(v[3]);
  }

  // Inserts v, walking from the hint or else from `start` (an owned tet, or kNoTet); false
  // (and nothing written) when the walks or the cavity leave the range, or slots run out.
  bool insert(VertexId v, TetId start) {
    const double* q = s_.point(v);
    TetId t = hint == kNoTet ? kNoTet : walk(hint, q);
    // start was owned when the batch began, so it is this thread's: still owned, or a slot
    // this thread killed (dead) and maybe reused
    if (t == kNoTet && start != kNoTet && !s_.mesh.is_dead(start) && owns(start)) t = walk(start, q);
    if (t == kNoTet || !grow(t, q) || !have_slots()) return false;
    fill(v);
    return true;
  }

  // Slots not used: dead, for the serial pass and later batches.
  void release(std::vector<TetId>& out) const {
    out.insert(out.end(), free_.begin(), free_.end());
    out.insert(out.end(), slots_ + next_, slots_ + n_slots_);
  }

  TetId hint = kNoTet;  // an owned live tet near the last insertion

 private:
  TetId walk(TetId t, const double* q) const;
  bool grow(TetId start, const double* q);
  bool have_slots() const {
    const std::size_t extra = bnd_.size() > cav_.size() ? bnd_.size() - cav_.size() : 0;
    return free_.size() + (n_slots_ - next_) >= extra;
  }
  TetId take_slot() {
    if (!free_.empty()) {
      TetId t = free_.back();
      free_.pop_back();
      return t;
    }
    return slots_[next_++];
  }
  void fill(VertexId v);
  void link_pairs(TetMesh& m);
  struct Slot {
    std::uint64_t key;
    FacetRef ref;
    std::uint32_t gen;
  };
  std::vector<Slot> table_;
  std::uint32_t gen_ = 0;

  DelaunayState& s_;
  Range range_;
  const TetId* slots_;
  std::size_t n_slots_, next_ = 0;
  std::vector<TetId> free_, cav_, made_;
  struct New {  // a new tet, read before any cavity slot is overwritten
    VertexId vert[4];
    FacetRef outer;
  };
  std::vector<New> fresh_;
  std::vector<FacetRef> bnd_;
  std::vector<std::pair<std::uint64_t, FacetRef>> edges_;
};

// Visibility walk (as cavity.cpp's, with the same hashed choice among exits so it cannot
// cycle), stopping with kNoTet at the first tet it does not own. t must be owned.
TetId CavityInserter::walk(TetId t, const double* q) const {
  const TetMesh& m = s_.mesh;
  const double* pts = s_.pts.data();
  std::uint64_t h = 0x9E3779B97F4A7C15ull ^ t;
  int from = -1;
  for (std::uint32_t step = 0; step < (1u << 16); ++step) {
    const int g = m.ghost_slot(t);
    FacetRef next;
    if (g >= 0) {
      if (orient_replaced(m, pts, s_.pred, t, g, q) == Sign::kPositive) return t;
      next = m.neighbor(t, g);
    } else {
      int exits[4], n = 0;
      for (int i = 0; i < 4; ++i)
        if (i != from && orient_replaced(m, pts, s_.pred, t, i, q) == Sign::kNegative) exits[n++] = i;
      if (n == 0) return t;  // q inside or on the boundary: t is in conflict with it either way
      h ^= h << 13, h ^= h >> 7, h ^= h << 17;
      next = m.neighbor(t, exits[h % static_cast<std::uint64_t>(n)]);
    }
    t = ref_tet(next);
    from = g >= 0 ? -1 : ref_facet(next);
    if (!owns(t)) return kNoTet;
  }
  return kNoTet;
}

// The tets in conflict with q, from start; false at the first one not owned. Membership is
// a byte per tet (s.in_cavity; a search of the list cost a fifth of this function), set only
// on owned tets, read only on tets next to owned ones, and cleared again by fill() or on
// failure, so no two threads touch the same byte.
bool CavityInserter::grow(TetId start, const double* q) {
  const TetMesh& m = s_.mesh;
  std::uint8_t* in = s_.in_cavity.data();
  cav_.assign(1, start);
  bnd_.clear();
  in[start] = 1;
  for (std::size_t i = 0; i < cav_.size(); ++i) {
    const TetId t = cav_[i];
    for (int f = 0; f < 4; ++f) {
      const TetId u = ref_tet(m.neighbor(t, f));
      if (in[u]) continue;
      if (!in_conflict(m, s_.pts.data(), s_.pred, u, q)) {
        bnd_.push_back(make_ref(t, f));
        continue;
      }
      if (!owns(u)) {
        for (TetId c : cav_) in[c] = 0;
        return false;
      }
      in[u] = 1;
      cav_.push_back(u);
    }
  }
  return true;
}

// Each edge of the cavity's boundary is held by exactly two new facets: pairs them through a
// small open-addressing table (a sort of the list cost more), rebuilt per insertion.
void CavityInserter::link_pairs(TetMesh& m) {
  std::size_t cap = 64;
  while (cap < 2 * edges_.size()) cap *= 2;
  if (table_.size() < cap) table_.resize(cap);
  ++gen_;
  std::size_t linked = 0;
  for (const auto& [key, ref] : edges_) {
    std::size_t h = (key * 0x9E3779B97F4A7C15ull) >> 40 & (cap - 1);
    while (table_[h].gen == gen_ && table_[h].key != key) h = (h + 1) & (cap - 1);
    if (table_[h].gen == gen_) {
      m.link(table_[h].ref, ref);
      table_[h].key = ~std::uint64_t{0};  // used up: a third facet on the edge would be a bug
      ++linked;
    } else {
      table_[h] = {key, ref, gen_};
    }
  }
  if (2 * linked != edges_.size())
    throw Error(ErrorCode::kInternal, "cavity kernel: the cavity boundary is not closed");
}

// One new tet per boundary facet (the cavity tet behind it with its far vertex replaced by
// v), linked to the outer neighbour and, across the edges of the boundary, to each other.
void CavityInserter::fill(VertexId v) {
  TetMesh& m = s_.mesh;
  const std::size_t nb = bnd_.size();
  made_.clear();
  for (std::size_t i = 0; i < nb; ++i) made_.push_back(i < cav_.size() ? cav_[i] : take_slot());
  std::vector<New>& fresh = fresh_;
  fresh.resize(nb);
  for (std::size_t i = 0; i < nb; ++i) {  // read everything before any slot is overwritten
    const TetId t = ref_tet(bnd_[i]);
    const int f = ref_facet(bnd_[i]);
    for (int k = 0; k < 4; ++k) fresh[i].vert[k] = k == f ? v : m.vertex(t, k);
    fresh[i].outer = m.neighbor(t, f);
    const int g = m.ghost_slot(t);
    if ((g < 0 || g == f) &&
        orient_replaced(m, s_.pts.data(), s_.pred, t, f, s_.point(v)) != Sign::kPositive)
      throw Error(ErrorCode::kInternal, "cavity kernel: a new tet would not be positive");
  }
  edges_.clear();
  for (std::size_t i = 0; i < nb; ++i) {
    const TetId n = made_[i];
    const int f = ref_facet(bnd_[i]);
    const VertexId* w = fresh[i].vert;
    m.set_tet(n, w[0], w[1], w[2], w[3]);
    m.link(make_ref(n, f), fresh[i].outer);
    for (int g = 0; g < 4; ++g) {
      if (g == f) continue;
      // facet g holds v and the boundary facet's edge opposite local vertex g
      const VertexId a = w[kOtherTwo[f][g][0]], b = w[kOtherTwo[f][g][1]];
      edges_.push_back({(std::uint64_t{std::min(a, b)} << 32) | std::max(a, b), make_ref(n, g)});
    }
  }
  link_pairs(m);
  for (TetId c : cav_) s_.in_cavity[c] = 0;
  for (std::size_t i = nb; i < cav_.size(); ++i) {
    m.kill(cav_[i]);
    free_.push_back(cav_[i]);
  }
  hint = made_[0];
}

}  // namespace

std::size_t insert_batch_by_cavity(DelaunayState& s) {
  const std::size_t np = s.pending.size();
  if (np == 0) return 0;
  const int parts = static_cast<int>(std::min<std::size_t>(s.rt.threads, np / 256 + 1));
  std::vector<std::size_t> b(parts + 1);
  for (int k = 0; k <= parts; ++k) b[k] = np * k / parts;
  // Each insertion adds about 6.75 tets net (the final count per point); 7 per point and a
  // margin per run (a run out of slots leaves its other points to the serial pass).
  std::vector<TetId> slots;
  s.allocate(7 * np + kMargin * std::size_t(parts), slots);
  std::vector<CavityInserter> ins;
  ins.reserve(parts);
  for (int k = 0; k < parts; ++k) {
    Range r{k == 0 ? 0 : s.pending[b[k]], k + 1 == parts ? 0xFFFFFFF0u : s.pending[b[k + 1]]};
    const std::size_t lo = 7 * b[k] + kMargin * k, hi = 7 * b[k + 1] + kMargin * (k + 1);
    ins.emplace_back(s, r, slots.data() + lo, hi - lo);
  }
  // Each point's located tet, kept only if its run owns it; read before any thread writes,
  // since another run may rewrite a tet it does not own.
  std::vector<TetId> start(np);
  parallel_tasks(s.rt, parts, [&](int k) {
    for (std::size_t i = b[k]; i < b[k + 1]; ++i) {
      const TetId t = s.loc[s.pending[i]];
      start[i] = t < s.mesh.size() && !s.mesh.is_dead(t) && ins[k].owns(t) ? t : kNoTet;
    }
  });
  std::vector<std::uint8_t> done(np, 0);
  parallel_tasks(s.rt, parts, [&](int k) {
    for (std::size_t i = b[k]; i < b[k + 1]; ++i) done[i] = ins[k].insert(s.pending[i], start[i]);
  });
  std::vector<VertexId> rest;
  for (std::size_t i = 0; i < np; ++i) {
    if (done[i]) s.loc[s.pending[i]] = kInserted;
    else rest.push_back(s.pending[i]);
  }
  for (const auto& in : ins) in.release(s.free_slots);
  const std::size_t serial = parts > 1 ? rest.size() : 0;
  if (parts > 1 && !rest.empty()) {
    // The points left go in one by one, one range holding everything, from the last
    // insertion of their own run (walks never leave the range now, so only slots can end it).
    s.allocate(7 * rest.size() + kMargin, slots);
    CavityInserter all(s, Range{0, 0xFFFFFFF0u}, slots.data(), slots.size());
    std::vector<VertexId> left;
    for (std::size_t i = 0; i < rest.size(); ++i) {
      const TetId t = s.loc[rest[i]];
      const TetId st = t < s.mesh.size() && !s.mesh.is_dead(t) ? t : kNoTet;
      if (all.hint == kNoTet && st == kNoTet) all.hint = ins[0].hint;
      if (all.insert(rest[i], st)) s.loc[rest[i]] = kInserted;
      else left.push_back(rest[i]);
    }
    all.release(s.free_slots);
    rest.swap(left);
  }
  s.pending.swap(rest);
  insert_remaining(s);  // whatever the slots did not cover (none, in practice)
  return serial;
}

}  // namespace dt3
