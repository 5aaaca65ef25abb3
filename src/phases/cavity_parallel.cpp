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
// facet with one (at least three vertices in its range; and, for a ghost tet whose hull
// plane holds the point, the real tet behind it, which has two), and it writes only owned
// tets, the new ones (all owned) and the back links of the cavity's outer neighbours. No tet
// has three vertices in two ranges, so no two threads touch a common tet. Conflicts never
// reach past an owned region unseen: the conflict region of a point is connected, so a
// thread that meets a conflicting tet it does not own stops there and leaves the point for
// a later pass, having written nothing. Inserting two points in disjoint owned regions at
// once is the same as inserting them one after the other, so each batch ends exactly
// Delaunay. The points left are tried again in slabs across the runs' borders (the same
// rules, with a slab of coordinates for a range of ids), then one by one.
//
//        cavity (tets whose circumsphere holds v)        new tets: one per boundary facet
//            b ------- c                                     b ------- c
//           / \  t1   / \                                   / \       / \  (in 2D)
//          /   \     /   \           ------->              /   \  v  /   \ .
//         a --- d ----- e                                 a --- d ----- e
//   boundary facet (a,b,d) of t1 -> tet (a,b,d) + v; its neighbour across it is kept.
#include "phases/cavity_parallel.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <utility>

#include "dt3/error.hpp"
#include "phases/conflict.hpp"

namespace dt3 {

namespace {

constexpr TetId kNoTet = 0xFFFFFFFFu;
constexpr TetId kNoStart = 0xFFFFFFFEu;  // a point's start during a pass: no owned tet (> kMaxTets)
static_assert(kNoStart > kMaxTets && kNoStart != kInserted);
constexpr VertexId kInCavity = 0xFFFFFFFDu;  // vertex 0 of a tet in the cavity being built
static_assert(kInCavity > kMaxVertices && kInCavity != kDeadVertex && kInCavity != kGhostVertex);
constexpr std::size_t kMargin = 4096;

// kOtherTwo[f][g]: the two local vertices other than f and g (f != g).
constexpr int kOtherTwo[4][4][2] = {
    {{0, 0}, {2, 3}, {1, 3}, {1, 2}},
    {{2, 3}, {0, 0}, {0, 3}, {0, 2}},
    {{1, 3}, {0, 3}, {0, 0}, {0, 1}},
    {{1, 2}, {0, 2}, {0, 1}, {0, 0}}};

// kFacetEdges[f][j] for the new tet on boundary facet f (its vertex f is the new point):
// facet g = kFacetVertex[f][j] of it holds the new point and the boundary edge of the two
// vertices other than f and g, given here as the bit shifts of their ids in made_ids_.
struct FacetEdge {
  int g, shift_a, shift_b;
};
constexpr std::array<std::array<FacetEdge, 3>, 4> facet_edges() {
  std::array<std::array<FacetEdge, 3>, 4> t{};
  for (int f = 0; f < 4; ++f)
    for (int j = 0; j < 3; ++j) {
      const int g = kFacetVertex[f][j];
      t[f][j] = {g, 8 * kOtherTwo[f][g][0], 8 * kOtherTwo[f][g][1]};
    }
  return t;
}
constexpr auto kFacetEdges = facet_edges();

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
// from `fresh` on (one contiguous block, so no list of them is ever built).
struct SlotBlock {
  const TetId* given;
  std::size_t n_given;
  TetId fresh;
  std::size_t lo, hi;
  TetId at(std::size_t j) const {
    return j < n_given ? given[j] : fresh + static_cast<TetId>(j - n_given);
  }
};

// The slot sequence for `need` new tets, cut into parts: first the dead slots on the free
// list (handed over in `given`), then a fresh block at the end of the mesh.
SlotBlock take_slots(DelaunayState& s, std::size_t need, std::vector<TetId>& given) {
  const std::size_t n = std::min(need, s.free_slots.size());
  given.assign(s.free_slots.end() - static_cast<std::ptrdiff_t>(n), s.free_slots.end());
  s.free_slots.resize(s.free_slots.size() - n);
  const TetId fresh = need > n ? s.grow(need - n) : static_cast<TetId>(s.mesh.size());
  return {given.data(), n, fresh, 0, need};
}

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

  // Inserts v, walking from the hint or else from `start` (an owned tet, or kNoTet); false
  // (and nothing written) when the walks or the cavity leave the range, or slots run out.
  bool insert(VertexId v, TetId start) {
    const double* q = s_.point(v);
    TetId t = hint == kNoTet ? kNoTet : walk(hint, q);
    // start was owned when the batch began, so it is this thread's: still owned, or a slot
    // this thread killed (dead) and maybe reused
    if (t == kNoTet && start != kNoTet && !s_.mesh.is_dead(start) && owns(start)) t = walk(start, q);
    if (t == kNoTet || !grow(t, q)) return false;
    if (!have_slots()) {  // the cavity is marked: undo that, or the next grow reads markers
      unmark();
      return false;
    }
    fill(v);
    return true;
  }

  // Slots not used: dead, for the serial pass and later batches.
  void release(std::vector<TetId>& out) const {
    out.insert(out.end(), free_.begin(), free_.end());
    for (std::size_t j = next_; j < slots_.hi; ++j) out.push_back(slots_.at(j));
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
  std::uint8_t number(std::uint8_t* mark, VertexId x);  // 0: no id left
  void link_pair(FacetRef r, std::uint8_t i, std::uint8_t j);
  void link_by_sort(std::size_t nb);

  static constexpr std::size_t kIds = 128;  // local ids of boundary vertices, 1..kIds-1
  std::vector<FacetRef> pairs_ = std::vector<FacetRef>(kIds * kIds, kNoFacet);
  std::array<VertexId, kIds> named_;  // the vertices with an id, n_named_ of them
  std::size_t n_named_ = 0;
  std::vector<std::uint32_t> made_ids_;  // per new tet: its vertices' local ids (bytes; v's is 0)
  std::uint8_t ghost_id_ = 0;
  std::size_t linked_ = 0;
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
  std::size_t n_cav_ = 0, n_bnd_ = 0;
};

// Visibility walk, stochastic as cavity.cpp's (a hash picks where the facets' order starts,
// so it cannot cycle), stopping with kNoTet at the first tet it does not own. t must be owned.
template <class Share>
TetId CavityInserter<Share>::walk(TetId t, const double* q) const {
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
      // The facets in an order that starts at a hashed one; the walk leaves by the first
      // that q is beyond (on average fewer tests than finding all of them first).
      h ^= h << 13, h ^= h >> 7, h ^= h << 17;
      int exit = -1;
      for (int j = 0, i = static_cast<int>(h & 3); j < 4; ++j, i = (i + 1) & 3)
        if (i != from && orient_replaced(m, pts, s_.pred, t, i, q) == Sign::kNegative) {
          exit = i;
          break;
        }
      if (exit < 0) return t;  // q inside or on the boundary: t is in conflict with it either way
      next = m.neighbor(t, exit);
    }
    t = ref_tet(next);
    from = g >= 0 ? -1 : ref_facet(next);
    if (!owns(t)) return kNoTet;
  }
  return kNoTet;
}

// The tets in conflict with q, from start; false at the first one not owned. A cavity tet is
// marked in its own record: its vertex 0 is swapped for kInCavity (kept in saved_), so the
// test costs no access besides the record that in_conflict() reads anyway (a byte array cost
// a cache miss of its own; a search of the list, a fifth of this function). Only owned tets
// are marked, and no other thread reads them (see the top); unmark() puts the vertex back.
template <class Share>
bool CavityInserter<Share>::grow(TetId start, const double* q) {
  TetMesh& m = s_.mesh;
  // cav_ holds 4 u + the facet of u that faces the tet it was reached from, which is in the
  // cavity already and so is not looked at again (the start has none: all four are). The
  // counts live in locals, the buffers only grow: push_back's bookkeeping was a tenth of
  // this function.
  std::size_t nc = 0, nb = 0;
  auto add = [&](TetId u, int back) {
    if (nc == cav_.size()) cav_.resize(2 * nc + 64), saved_.resize(2 * nc + 64);
    cav_[nc] = make_ref(u, back);
    saved_[nc++] = m.vertex(u, 0);
    m.tet(u)[0] = kInCavity;
  };
  auto visit = [&](TetId t, int f) {  // false: a conflicting tet this thread does not own
    const FacetRef r = m.neighbor(t, f);
    const TetId u = ref_tet(r);
    if (m.vertex(u, 0) == kInCavity) return true;
    if (!conflict(u, q)) {
      if (nb == bnd_.size()) bnd_.resize(2 * nb + 64);
      bnd_[nb++] = make_ref(t, f);
      return true;
    }
    if (!owns(u)) return false;
    add(u, ref_facet(r));
    return true;
  };
  add(start, 0);
  bool ok = visit(start, 0);
  for (int f = 1; f < 4 && ok; ++f) ok = visit(start, f);
  for (std::size_t i = 1; i < nc && ok; ++i) {
    const TetId t = ref_tet(cav_[i]);
    const int* other = kFacetVertex[ref_facet(cav_[i])];  // the three facets but the back one
    ok = visit(t, other[0]) && visit(t, other[1]) && visit(t, other[2]);
  }
  n_cav_ = nc, n_bnd_ = nb;
  if (!ok) unmark();
  return ok;
}

// in_conflict(), minding the marks: a ghost whose hull plane holds q answers as the real tet
// behind it, which may be in this cavity, marked (it is then in conflict). That tet has at
// least two vertices in this thread's share, so no other thread marks or writes it.
template <class Share>
bool CavityInserter<Share>::conflict(TetId u, const double* q) const {
  const TetMesh& m = s_.mesh;
  const int g = m.ghost_slot(u);
  if (g >= 0) {
    const Sign o = orient_replaced(m, s_.pts.data(), s_.pred, u, g, q);
    if (o != Sign::kZero) return o == Sign::kPositive;
    if (m.vertex(ref_tet(m.neighbor(u, g)), 0) == kInCavity) return true;
  }
  return in_conflict(m, s_.pts.data(), s_.pred, u, q);
}

template <class Share>
void CavityInserter<Share>::unmark() {
  for (std::size_t i = 0; i < n_cav_; ++i) s_.mesh.tet(ref_tet(cav_[i]))[0] = saved_[i];
}

// Boundary vertex x gets a small local id (its byte in s.vertex_mark, 0 = none; only the
// owning thread ever writes a vertex's byte, as all of a cavity's vertices lie in its share;
// the infinite vertex's id is kept per inserter). 0 when there are too many for the table.
template <class Share>
std::uint8_t CavityInserter<Share>::number(std::uint8_t* mark, VertexId x) {
  std::uint8_t& id = x == kGhostVertex ? ghost_id_ : mark[x];
  // Without a branch (whether x is new to this cavity was a tenth of the mispredictions): x
  // is written to the list always and kept only when it gets an id.
  const std::uint32_t old = id, fresh = std::uint32_t{old == 0} & std::uint32_t{n_named_ + 1 < kIds};
  named_[n_named_] = x;
  n_named_ += fresh;
  id = static_cast<std::uint8_t>(old | (n_named_ & (0u - fresh)));
  return id;
}

// Each edge of the cavity's boundary is held by exactly two new facets. They meet in a table
// indexed by the edge's two local ids, which they leave empty again (a hash of the vertex
// ids cost half of fill(); turning around each edge through the cavity cost more still).
// Without branches, by masks: which id is the smaller, and whether a facet comes first or
// second, are coin tosses (they were a third of the kernel's mispredicted branches). The
// first facet's link is written as kNoFacet; its pair, coming second, overwrites it.
template <class Share>
void CavityInserter<Share>::link_pair(FacetRef r, std::uint8_t i, std::uint8_t j) {
  const std::uint32_t a = i, b = j, lower = a ^ ((a ^ b) & (0u - std::uint32_t{b < a}));
  FacetRef& e = pairs_[std::size_t{lower} * kIds + (a ^ b ^ lower)];
  const FacetRef old = e;
  const std::uint32_t second = 0u - std::uint32_t{old != kNoFacet};  // all ones or zero
  s_.mesh.link_at((old & second) | (r & ~second)) = r;  // old's link, or r's own ...
  s_.mesh.link_at(r) = old;                             // ... then overwritten
  e = r | second;  // kNoFacet is all ones
  linked_ += second & 1;
}

// One new tet per boundary facet (the cavity tet behind it with its far vertex replaced by
// v), linked to the outer neighbour and, across the edges of the boundary, to each other;
// the cavity's slots are freed only afterwards, for the next insertions.
template <class Share>
void CavityInserter<Share>::fill(VertexId v) {
  TetMesh& m = s_.mesh;
  unmark();  // the cavity tets' vertices are read below; they are killed at the end
  if (make_tets(v)) link_by_ids(n_bnd_);
  else link_by_sort(n_bnd_);
  for (std::size_t k = 0; k < n_named_; ++k)
    if (named_[k] != kGhostVertex) s_.vertex_mark[named_[k]] = 0;
  n_named_ = 0;
  ghost_id_ = 0;
  for (std::size_t i = 0; i < n_cav_; ++i) {
    const TetId c = ref_tet(cav_[i]);
    m.kill(c);
    free_.push_back(c);
  }
  hint = made_[0];
}

// The new tets, each linked to its outer neighbour, with the local ids of their boundary
// vertices (made_ids_); false when the ids ran out.
template <class Share>
bool CavityInserter<Share>::make_tets(VertexId v) {
  TetMesh& m = s_.mesh;
  const std::size_t nb = n_bnd_;
  bool small = true;
  made_.resize(nb);
  made_ids_.resize(nb);
  // Base pointers in locals: the marks are bytes, and a byte store may alias any member, so
  // through s_ and this every access would reload them.
  std::uint8_t* const mark = s_.vertex_mark.data();
  const FacetRef* const bnd = bnd_.data();
  TetId* const made = made_.data();
  std::uint32_t* const made_ids = made_ids_.data();
  const double* const q = s_.point(v);
  for (std::size_t i = 0; i < nb; ++i) {
    const TetId t = ref_tet(bnd[i]);
    const int f = ref_facet(bnd[i]);
    // Insurance against a cavity that is not star-shaped (a bug, never the input: exact
    // predicates make the conflict region star-shaped): a real tet the point cannot see
    // would come out flat or inverted. Only with Options::check and in debug builds: it
    // cost 6% of the insertion time (400K points, 1 thread, minimums of 11 runs).
    if (s_.check_cavities) {
      const int g = m.ghost_slot(t);
      if ((g < 0 || g == f) && orient_replaced(m, s_.pts.data(), s_.pred, t, f, q) != Sign::kPositive)
        throw Error(ErrorCode::kInternal, "cavity kernel: a new tet would not be positive");
    }
    const TetId n = take_slot();
    VertexId w[4];
    std::copy_n(m.tet(t), 4, w);
    const FacetRef out = m.neighbor(t, f);
    std::uint32_t ids = 0;  // the local id of each vertex of the new tet but v, a byte each
    for (int k : kFacetVertex[f]) {  // (a table, not a test of k == f: that one mispredicts)
      const std::uint8_t id = number(mark, w[k]);
      small = small && id != 0;
      ids |= std::uint32_t{id} << (8 * k);
    }
    w[f] = v;
    m.set_tet(n, w[0], w[1], w[2], w[3]);
    m.link(make_ref(n, f), out);
    made[i] = n;
    made_ids[i] = ids;
  }
  return small;
}

// Pairs the new tets' facets through v across the boundary edges, by the edges' local ids.
template <class Share>
void CavityInserter<Share>::link_by_ids(std::size_t nb) {
  linked_ = 0;
  for (std::size_t i = 0; i < nb; ++i) {
    const int f = ref_facet(bnd_[i]);
    const std::uint32_t ids = made_ids_[i];
    for (const FacetEdge& e : kFacetEdges[f])  // a table: a test of g == f mispredicts
      link_pair(make_ref(made_[i], e.g), static_cast<std::uint8_t>(ids >> e.shift_a),
                static_cast<std::uint8_t>(ids >> e.shift_b));
  }
  if (2 * linked_ != 3 * nb)  // an unpaired facet would also be left in the table
    throw Error(ErrorCode::kInternal, "cavity kernel: the cavity boundary is not closed");
}

// The pairing for a boundary with more vertices than the table has ids (rare: large cavities
// of co-spherical points): sort the facets by edge.
template <class Share>
void CavityInserter<Share>::link_by_sort(std::size_t nb) {
  TetMesh& m = s_.mesh;
  ++sorted;
  edges_.clear();
  for (std::size_t i = 0; i < nb; ++i) {
    const int f = ref_facet(bnd_[i]);
    const VertexId* w = m.tet(made_[i]);
    for (int g = 0; g < 4; ++g) {
      if (g == f) continue;
      edges_.push_back({edge_key(w[kOtherTwo[f][g][0]], w[kOtherTwo[f][g][1]]), make_ref(made_[i], g)});
    }
  }
  if (!link_edge_pairs(m, edges_))
    throw Error(ErrorCode::kInternal, "cavity kernel: the cavity boundary is not closed");
}

// The points a pass left, in id order, each with a start: a tet near it (its run's last
// insertion when it was stopped) or kNoStart; kInserted once a later pass puts it in.
struct Stopped {
  BigVector<VertexId> v;
  BigVector<TetId> start;
  std::size_t size() const { return v.size(); }
  void add(VertexId x, TetId t) { v.push_back(x), start.push_back(t); }
  // Drops the points put in, marking them in loc (unless the last batch freed it).
  void keep_left(BigVector<TetId>& loc) {
    std::size_t k = 0;
    for (std::size_t j = 0; j < v.size(); ++j) {
      if (start[j] != kInserted) v[k] = v[j], start[k++] = start[j];
      else if (!loc.empty()) loc[v[j]] = kInserted;
    }
    v.resize(k), start.resize(k);
  }
};

// The second pass: the points a run's border stopped lie along that border. Slabs across
// it (cut at quantiles of the points' coordinate along their widest axis) insert most of them
// in parallel; only those near where a slab border crosses a run border are left in rest.
void slab_pass(DelaunayState& s, int parts, Stopped& rest, CavityBatchStats& out) {
  const std::size_t m = rest.size();
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) lo[a] = hi[a] = s.point(rest.v[0])[a];
  for (VertexId v : rest.v)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], s.point(v)[a]), hi[a] = std::max(hi[a], s.point(v)[a]);
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
  std::vector<double> x(m), cut(parts + 1);
  for (std::size_t j = 0; j < m; ++j) x[j] = s.point(rest.v[j])[axis];
  cut[0] = -std::numeric_limits<double>::infinity(), cut[parts] = std::numeric_limits<double>::infinity();
  for (int k = 1; k < parts; ++k) {
    std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(m * k / parts), x.end());
    cut[k] = x[m * k / parts];
  }
  std::vector<std::vector<std::size_t>> mine(parts);
  for (std::size_t j = 0; j < m; ++j) {
    const double c = s.point(rest.v[j])[axis];
    mine[std::upper_bound(cut.begin() + 1, cut.end() - 1, c) - cut.begin() - 1].push_back(j);
  }
  std::vector<TetId> given;
  std::vector<std::size_t> first(parts + 1, 0);
  for (int k = 0; k < parts; ++k) first[k + 1] = first[k] + 7 * mine[k].size() + kMargin;
  const SlotBlock all_slots = take_slots(s, first[parts], given);
  std::vector<CavityInserter<Slab>> ins;
  ins.reserve(parts);
  for (int k = 0; k < parts; ++k) {
    SlotBlock part = all_slots;
    part.lo = first[k], part.hi = first[k + 1];
    ins.emplace_back(s, Slab{s.pts.data(), axis, cut[k], cut[k + 1]}, part);
  }
  // The start tets are checked before any thread writes, as in the first pass.
  parallel_tasks(s.rt, parts, [&](int k) {
    for (std::size_t j : mine[k]) {
      TetId& t = rest.start[j];
      if (!(t < s.mesh.size() && !s.mesh.is_dead(t) && ins[k].owns(t))) t = kNoStart;
    }
  });
  parallel_tasks(s.rt, parts, [&](int k) {
    for (std::size_t j : mine[k]) {
      TetId& t = rest.start[j];
      if (ins[k].insert(rest.v[j], t == kNoStart ? kNoTet : t)) t = kInserted;
    }
  });
  for (const auto& in : ins) in.release(s.free_slots), out.sorted += in.sorted;
  rest.keep_left(s.loc);
}

// The last pass: the points left go in one by one, one range holding everything, from the
// last insertion of their own run (walks never leave the range now, so only slots can end
// it). With one run these are the points its slots did not cover: insert_remaining() would
// take them too, but its per-tet marks cost 4 bytes per tet (sphere shell, 1M points,
// 1 thread: 508 points, peak 339 -> 286 MB).
void serial_pass(DelaunayState& s, TetId hint, Stopped& rest, CavityBatchStats& out) {
  std::vector<TetId> given;
  CavityInserter<Range> all(s, Range{0, 0xFFFFFFF0u}, take_slots(s, 7 * rest.size() + kMargin, given));
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const TetId t = rest.start[i];
    const TetId st = t < s.mesh.size() && !s.mesh.is_dead(t) ? t : kNoTet;
    if (all.hint == kNoTet && st == kNoTet) all.hint = hint;
    if (all.insert(rest.v[i], st)) rest.start[i] = kInserted;
  }
  all.release(s.free_slots);
  out.sorted += all.sorted;
  rest.keep_left(s.loc);
}

// A batch's points for the first pass, from the pending list and loc (every batch but the
// last), or from a LastBatch. Each run k visits its own in id order through visit(k, f),
// which calls f(v, start) (start: kNoStart or a tet the run owned before any thread wrote).
class BatchPoints {
 public:
  BatchPoints(DelaunayState& s, LastBatch* last) : s_(s), last_(last) {}
  std::size_t size() const { return last_ ? last_->size() : s_.pending.size(); }
  VertexId nth(std::size_t k) const { return last_ ? last_->nth(k) : s_.pending[k]; }

  // Checks the start tets against the runs' ranges, before any thread writes.
  void check_starts(const std::vector<CavityInserter<Range>>& ins, const std::vector<std::size_t>& b) {
    const int parts = static_cast<int>(ins.size());
    auto checked = [&](int k, TetId t) {
      return t < s_.mesh.size() && !s_.mesh.is_dead(t) && ins[k].owns(t) ? t : kNoStart;
    };
    if (!last_) {
      parallel_tasks(s_.rt, parts, [&](int k) {
        for (std::size_t i = b[k]; i < b[k + 1]; ++i) s_.loc[s_.pending[i]] = checked(k, s_.loc[s_.pending[i]]);
      });
      return;
    }
    // The last batch: run k checks the starts of the inserted vertices in its range, and
    // the one it enters with (read first: it may be the run before's to check).
    entry_.resize(parts);
    for (int k = 0; k < parts; ++k) entry_[k] = last_->start_of(lo(ins[k]));
    parallel_tasks(s_.rt, parts, [&](int k) {
      entry_[k] = checked(k, entry_[k]);
      for (std::size_t j = first_in(ins[k]); j < last_->in.size() && last_->in[j] < hi(ins[k]); ++j)
        last_->tet[j] = checked(k, last_->tet[j]);
    });
  }

  template <class F>
  void visit(int k, const CavityInserter<Range>& in, const std::vector<std::size_t>& b, F&& f) {
    if (!last_) {
      for (std::size_t i = b[k]; i < b[k + 1]; ++i) f(s_.pending[i], s_.loc[s_.pending[i]]);
      return;
    }
    TetId start = entry_[k];
    std::size_t j = first_in(in);
    const VertexId end = hi(in);
    for (VertexId v = lo(in); v < end; ++v) {
      if (j < last_->in.size() && last_->in[j] == v) {
        start = last_->tet[j++];
        continue;
      }
      f(v, start);
    }
  }

 private:
  VertexId lo(const CavityInserter<Range>& in) const { return in.range().lo; }
  VertexId hi(const CavityInserter<Range>& in) const {
    return static_cast<VertexId>(std::min<std::size_t>(in.range().hi, s_.vertices()));
  }
  std::size_t first_in(const CavityInserter<Range>& in) const {
    return static_cast<std::size_t>(std::lower_bound(last_->in.begin(), last_->in.end(), lo(in)) - last_->in.begin());
  }

  DelaunayState& s_;
  LastBatch* last_;
  std::vector<TetId> entry_;
};

}  // namespace

CavityBatchStats insert_batch_by_cavity(DelaunayState& s, LastBatch* last) {
  BatchPoints points(s, last);
  const std::size_t np = points.size();
  if (np == 0) return {};
  const int parts = static_cast<int>(std::min<std::size_t>(s.rt.threads, np / 256 + 1));
  std::vector<std::size_t> b(parts + 1);
  for (int k = 0; k <= parts; ++k) b[k] = np * k / parts;
  if (s.vertex_mark.size() * 3 < s.pts.size()) s.vertex_mark.assign(s.pts.size() / 3, 0);
  // Each run gets s.cavity_rate slots per point and a margin. Slots given and not used stay
  // dead, faulted in for nothing, so the rate is the last batch's (see the end); a run that
  // runs out leaves its last points to the slab pass, which costs little more.
  const std::size_t live_before = s.mesh.size() - s.free_slots.size();
  std::vector<std::size_t> first(parts + 1, 0);
  for (int k = 0; k < parts; ++k)
    first[k + 1] = first[k] + static_cast<std::size_t>(s.cavity_rate * double(b[k + 1] - b[k])) + kMargin;
  std::vector<TetId> given;
  const SlotBlock all_slots = take_slots(s, first[parts], given);
  std::vector<CavityInserter<Range>> ins;
  ins.reserve(parts);
  for (int k = 0; k < parts; ++k) {
    Range r{k == 0 ? 0 : points.nth(b[k]), k + 1 == parts ? 0xFFFFFFF0u : points.nth(b[k + 1])};
    SlotBlock part = all_slots;
    part.lo = first[k], part.hi = first[k + 1];
    ins.emplace_back(s, r, part);
  }
  // Each point starts from its start tet, kept only if its run owns it (checked before any
  // thread writes, since another run may rewrite a tet it does not own); the points a run
  // stops are kept, in id order, with a tet near them for the second pass.
  points.check_starts(ins, b);
  std::vector<Stopped> stopped(parts);
  parallel_tasks(s.rt, parts, [&](int k) {
    points.visit(k, ins[k], b, [&](VertexId v, TetId t) {
      if (ins[k].insert(v, t == kNoStart ? kNoTet : t)) {
        if (!last) s.loc[v] = kInserted;
      } else {
        stopped[k].add(v, ins[k].hint == kNoTet ? kNoStart : ins[k].hint);
      }
    });
  });
  Stopped rest = std::move(stopped[0]);
  for (int k = 1; k < parts; ++k) {
    rest.v.insert(rest.v.end(), stopped[k].v.begin(), stopped[k].v.end());
    rest.start.insert(rest.start.end(), stopped[k].start.begin(), stopped[k].start.end());
    stopped[k] = Stopped();
  }
  // Freed now: the mesh is at its largest from here on.
  BigVector<VertexId>().swap(s.pending);
  CavityBatchStats out;
  for (const auto& in : ins) in.release(s.free_slots), out.sorted += in.sorted;
  if (parts > 1 && rest.size() >= 64 * std::size_t(parts)) {
    out.slab = rest.size();
    slab_pass(s, parts, rest, out);
  }
  out.serial = rest.size();
  if (rest.size() != 0) serial_pass(s, ins[0].hint, rest, out);
  // What is left goes to insert_remaining() with its start in loc (recreated if the last
  // batch freed it).
  if (rest.size() != 0 && s.loc.empty()) s.loc.assign(s.vertices(), kInserted);
  for (std::size_t i = 0; i < rest.size(); ++i) s.loc[rest.v[i]] = rest.start[i];
  s.pending.swap(rest.v);
  insert_remaining(s);  // whatever the slots did not cover (none, in practice)
  // The net tets per point of this batch, for the next one's slots, with a little over: the
  // rate changes little from batch to batch (measured at 1M points, the three parallel
  // batches: uniform 6.79, 6.74, 6.75; sphere shell 6.70, 6.66, 6.71). With 7 for every
  // batch, 225K slots were left dead at the end of 1M uniform points; now about 40K.
  const std::size_t live_after = s.mesh.size() - s.free_slots.size();
  s.cavity_rate = std::clamp(1.005 * double(live_after - live_before) / double(np) + 0.01, 1.0, 7.0);
  return out;
}

}  // namespace dt3
