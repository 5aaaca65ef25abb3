// cavity_inserter.cpp - see cavity_inserter.hpp.
//
//        cavity (tets whose circumsphere holds v)        new tets: one per boundary facet
//            b ------- c                                     b ------- c
//           / \  t1   / \                                   / \       / \  (in 2D)
//          /   \     /   \           ------->              /   \  v  /   \ .
//         a --- d ----- e                                 a --- d ----- e
//   boundary facet (a,b,d) of t1 -> tet (a,b,d) + v; its neighbour across it is kept.
#include "phases/cavity_inserter.hpp"

#include <algorithm>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "dt3/error.hpp"
#include "phases/conflict.hpp"

namespace dt3::cavity {

namespace {

// kOtherTwo[f][g]: the two local vertices other than f and g (f != g).
constexpr int kOtherTwo[4][4][2] = {
    {{0, 0}, {2, 3}, {1, 3}, {1, 2}},
    {{2, 3}, {0, 0}, {0, 3}, {0, 2}},
    {{1, 3}, {0, 3}, {0, 0}, {0, 1}},
    {{1, 2}, {0, 2}, {0, 1}, {0, 0}}};

// One bit per vertex word of a record that holds a marker (kInCavity, kDeadVertex or the
// infinite vertex, all >= kInCavity): 0 for a real tet outside the cavity, the usual case.
// One compare of all four: with the four scalar tests of is_ghost() in its place, 1.016-1.019
// of the time (1M uniform, 2 threads, 12 interleaved runs).
inline unsigned markers(const VertexId* w) {
  static_assert(kInCavity < kDeadVertex && kDeadVertex < kGhostVertex);
#if defined(__SSE2__)
  // SSE2 compares signed: flip the top bit of both sides for the unsigned order
  const __m128i top = _mm_set1_epi32(static_cast<int>(0x80000000u));
  const __m128i x = _mm_xor_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(w)), top);
  const __m128i low = _mm_set1_epi32(static_cast<int>((kInCavity - 1) ^ 0x80000000u));
  return static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpgt_epi32(x, low))));
#else
  return unsigned{w[0] >= kInCavity} | unsigned{w[1] >= kInCavity} << 1 |
         unsigned{w[2] >= kInCavity} << 2 | unsigned{w[3] >= kInCavity} << 3;
#endif
}

// Boundary vertex x gets a local id 1, 2, ... in its byte of the marks (0 = none yet; only the
// owning thread ever writes a vertex's byte, as all of a cavity's vertices lie in its share),
// the infinite vertex in *ghost (not a member: its address would put count in memory). Past
// kIds - 1 vertices every new one gets kIds - 1 again (count tells). Without a branch
// (whether x is new to the cavity was a tenth of the mispredictions), on a local object whose
// count stays in a register (a byte store may alias any member). named gets x always and
// keeps it only when x is new.
template <std::uint32_t kIds>
struct LocalIds {
  std::uint8_t* mark;
  VertexId* named;
  std::uint8_t* ghost;
  std::uint32_t count = 0;
  std::uint32_t operator()(VertexId x) {
    std::uint8_t& id = x == kGhostVertex ? *ghost : mark[x];
    const std::uint32_t old = id, fresh = std::uint32_t{old == 0};
    named[std::min(count, kIds - 1)] = x;
    count += fresh;
    id = static_cast<std::uint8_t>(old | (std::min(count, kIds - 1) & (0u - fresh)));
    return id;
  }
};
}  // namespace

SlotBlock take_slots(DelaunayState& s, std::size_t need, std::vector<TetId>& given) {
  const std::size_t n = std::min(need, s.free_slots.size());
  if (n == s.free_slots.size()) {  // all of them (the usual case): the list itself, no copy
    given.clear();
    given.swap(s.free_slots);
  } else {
    given.assign(s.free_slots.end() - static_cast<std::ptrdiff_t>(n), s.free_slots.end());
    s.free_slots.resize(s.free_slots.size() - n);
  }
  const TetId fresh = need > n ? s.grow(need - n) : static_cast<TetId>(s.mesh.size());
  return {given.data(), n, fresh, 0, need};
}

SlotBlock topped_up(DelaunayState& s, const SlotBlock& left, std::size_t need, std::vector<TetId>& list) {
  SlotBlock listed = left;  // its listed part
  listed.hi = std::max(left.lo, std::min(left.hi, left.n_given));
  list.clear();
  list.reserve(listed.size() + (need > left.size() ? need - left.size() : 0));
  listed.list_into(list);
  if (need > left.size()) {
    std::vector<TetId> given;
    const SlotBlock extra = take_slots(s, need - left.size(), given);
    extra.list_into(list);
  }
  const std::size_t fresh_lo = std::max(left.lo, left.n_given);
  const std::size_t n_fresh = left.hi > fresh_lo ? left.hi - fresh_lo : 0;
  return left.fresh_from(fresh_lo - left.n_given, list.data(), list.size(), n_fresh);
}

SlotBlock joined_slots(const SlotBlock& a, const SlotBlock& b, std::vector<TetId>& list) {
  if (a.n_fresh != SlotBlock::kOneRun || b.n_fresh != SlotBlock::kOneRun)
    throw Error(ErrorCode::kInternal, "cavity kernel: joining slot blocks of two fresh runs each");
  auto listed_hi = [](const SlotBlock& x) { return std::max(x.lo, std::min(x.hi, x.n_given)); };
  auto fresh_lo = [](const SlotBlock& x) { return std::max(x.lo, x.n_given); };
  auto first_fresh = [&](const SlotBlock& x) { return x.fresh + static_cast<TetId>(fresh_lo(x) - x.n_given); };
  list.clear();
  for (std::size_t j = a.lo; j < listed_hi(a); ++j) list.push_back(a.at(j));
  for (std::size_t j = b.lo; j < listed_hi(b); ++j) list.push_back(b.at(j));
  const std::size_t na = a.hi - listed_hi(a), nb = b.hi - listed_hi(b);
  SlotBlock out{list.data(), list.size(), first_fresh(a), 0, list.size() + na + nb};
  out.n_fresh = na;
  out.fresh2 = first_fresh(b);
  return out;
}

template <class Share>
bool CavityInserter<Share>::insert(VertexId v, TetId start) {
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
// Visibility walk, stochastic as cavity.cpp's (a hash picks where the facets' order starts,
// so it cannot cycle), stopping with kNoTet at the first tet it does not own. t must be owned.
template <class Share>
TetId CavityInserter<Share>::walk(TetId t, const double* q) const {
  const TetMesh& m = s_.mesh;
  const double* pts = s_.pts.data();
  std::uint64_t h = 0x9E3779B97F4A7C15ull ^ t;
  int from = -1;
  Predicates::Tally tally;  // (counted once at the end: see Predicates::Tally)
  struct Count {
    const Predicates::Tally& tally;
    ~Count() { Predicates::count_static(tally); }
  } count{tally};
  for (std::uint32_t step = 0; step < (1u << 16); ++step) {
    const int g = m.ghost_slot(t);
    FacetRef next;
    if (g >= 0) {
      if (orient_replaced(m, pts, s_.pred, t, g, q, tally) == Sign::kPositive) return t;
      next = m.neighbor(t, g);
    } else {
      // The facets in an order that starts at a hashed one; the walk leaves by the first
      // that q is beyond (on average fewer tests than finding all of them first).
      h ^= h << 13, h ^= h >> 7, h ^= h << 17;
      int exit = -1;
      for (int j = 0, i = static_cast<int>(h & 3); j < 4; ++j, i = (i + 1) & 3)
        if (i != from && orient_replaced(m, pts, s_.pred, t, i, q, tally) == Sign::kNegative) {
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
// are marked, and no other thread reads them (cavity_parallel.cpp); unmark() puts the vertex
// back when the insertion fails, while fill() kills the cavity tets marked as they are.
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
    // Its neighbours are visited later in this search: their records are fetched now, while
    // the tets before them in the queue are tested (1M points, 2 threads, interleaved, 10 runs:
    // 5% faster; their apexes' points fetched ahead as well: 7% slower than this; the walk's
    // neighbours fetched ahead: no change).
    for (int f = 0; f < 4; ++f) __builtin_prefetch(m.tet(ref_tet(m.neighbor(u, f))));
  };
  // The neighbours of t across facets fs[0..n): the real ones not in the cavity are tested
  // two at a time (Predicates::insphere_pair, one filter on two lanes: 400K uniform points, 1
  // thread, 12 interleaved runs, 0.987 of the time), then all are taken in order (a ghost's
  // answer may depend on what joined just before). false: a conflicting tet this thread does
  // not own.
  const double* const pts = s_.pts.data();
  Predicates::Tally tally;  // (counted once at the end: see Predicates::Tally)
  auto visit = [&](std::size_t ci, const int* fs, int n) {
    const TetId t = ref_tet(cav_[ci]);
    FacetRef r[4];
    int test[4], todo = 0;
    signed char in[4];  // -1 in the cavity already, 0 or 1 tested, 2 a ghost to test in turn
    const double* p[4][4];
    for (int j = 0; j < n; ++j) {
      r[j] = m.neighbor(t, fs[j]);
      const VertexId* w = m.tet(ref_tet(r[j]));
      if (w[0] == kInCavity) {
        in[j] = -1;
      } else if (markers(w) == 0) [[likely]] {
        for (int i = 0; i < 4; ++i) p[todo][i] = point_of(pts, w[i]);
        test[todo++] = j;
      } else {  // a ghost (a neighbour is never dead)
        in[j] = 2;
      }
    }
    int k = 0;
    for (; k + 1 < todo; k += 2) {
      Sign o[2];
      s_.pred.insphere_pair(p[k], p[k + 1], q, o, tally);
      in[test[k]] = o[0] == Sign::kPositive, in[test[k + 1]] = o[1] == Sign::kPositive;
    }
    if (k < todo) in[test[k]] = s_.pred.insphere(p[k][0], p[k][1], p[k][2], p[k][3], q, tally) == Sign::kPositive;
    for (int j = 0; j < n; ++j) {
      if (in[j] < 0) continue;
      const TetId u = ref_tet(r[j]);
      if (in[j] == 2 ? !conflict(u, q) : in[j] == 0) {
        if (nb == bnd_.size()) bnd_.resize(2 * nb + 64), bnd_v0_.resize(2 * nb + 64);
        bnd_v0_[nb] = saved_[ci];
        bnd_[nb++] = make_ref(t, fs[j]);
        continue;
      }
      if (!owns(u)) return false;
      add(u, ref_facet(r[j]));
    }
    return true;
  };
  static constexpr int kAll[4] = {0, 1, 2, 3};
  add(start, 0);
  bool ok = visit(0, kAll, 4);
  for (std::size_t i = 1; i < nc && ok; ++i)  // the three facets but the back one
    ok = visit(i, kFacetVertex[ref_facet(cav_[i])], 3);
  n_cav_ = nc, n_bnd_ = nb;
  Predicates::count_static(tally);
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

// One new tet per boundary facet (the cavity tet behind it with its far vertex replaced by
// v), linked to the outer neighbour and, across the edges of the boundary, to each other;
// the cavity's slots are freed only afterwards, for the next insertions.
template <class Share>
void CavityInserter<Share>::fill(VertexId v) {
  TetMesh& m = s_.mesh;
  // The cavity tets keep their marks (make_tets() takes each one's vertex 0 from bnd_v0_)
  // until they are killed at the end, but for the check, which reads them whole.
  if (s_.check_cavities) unmark();
  if (make_tets(v)) {
    link_by_ids(n_bnd_);
    for (std::size_t k = 0; k < n_named_; ++k)
      if (named_[k] != kGhostVertex) s_.vertex_mark[named_[k]] = 0;
  } else {  // make_tets() left entries in the table that link_by_ids() would have emptied,
    // and marks of vertices named_ had no room for
    std::fill(pairs_.begin(), pairs_.end(), kNoFacet);
    for (std::size_t i = 0; i < n_bnd_; ++i)
      for (int k = 0; k < 4; ++k)
        if (const VertexId x = m.vertex(made_[i], k); x != kGhostVertex) s_.vertex_mark[x] = 0;
    link_by_sort(n_bnd_);
  }
  for (std::size_t i = 0; i < n_cav_; ++i) {
    const TetId c = ref_tet(cav_[i]);
    m.kill(c);
    free_.push_back(c);
  }
  hint = made_[0];
}

// The new tets, each linked to its outer neighbour, with the local ids of their boundary
// vertices (made_ids_), each new facet through v entered in the edge table; false when the
// ids ran out.
//
// The boundary facets, all outward from the cavity, make a closed oriented surface, so each
// boundary edge is run through a -> b by one facet and b -> a by the other. The new facet
// through v and the directed edge a -> b of its boundary facet goes into pairs_[a][b]
// (link_by_ids() takes its partner from pairs_[b][a]):
//
//          c2            boundary facet f of the cavity tet, as kFacetVertex[f] lists it:
//         /  \           c0 -> c1 -> c2; the new tet's facet opposite c2 holds v, c0, c1
//       c0 -> c1          and so goes in at [c0][c1] (opposite c0: [c1][c2]; c1: [c2][c0])
//
// (the ordered table replaced a symmetric one whose two facets per edge took a compare and
// two masked stores each; 200K uniform points, 1 thread: instructions 4.79G -> 4.40G, and
// 4.32G with the ids' count in a register; 1M, 2 threads, 10 interleaved runs: 0.915 of the
// time.)
template <class Share>
bool CavityInserter<Share>::make_tets(VertexId v) {
  TetMesh& m = s_.mesh;
  const std::size_t nb = n_bnd_;
  std::uint8_t ghost_id = 0;
  LocalIds<std::uint32_t{kIds}> number{s_.vertex_mark.data(), named_.data(), &ghost_id};
  made_.resize(nb);
  made_ids_.resize(nb);
  // Base pointers in locals: the marks are bytes, and a byte store may alias any member, so
  // through s_ and this every access would reload them.
  const FacetRef* const bnd = bnd_.data();
  const VertexId* const bnd_v0 = bnd_v0_.data();
  TetId* const made = made_.data();
  std::uint32_t* const made_ids = made_ids_.data();
  FacetRef* const pairs = pairs_.data();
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
    // t's vertex 0 from bnd_v0_ (its record holds the cavity mark there), the rest word by
    // word: a 16-byte load of a record with a 4-byte store to it still in flight waits for it.
    // Not undoing the marks first (a store per cavity tet, then such loads of the same
    // records): 1M uniform, 2 threads, 12 interleaved runs: 0.977 of the time.
    const VertexId* const rec = m.tet(t);
    const VertexId w[4] = {bnd_v0[i], rec[1], rec[2], rec[3]};
    const FacetRef out = m.neighbor(t, f);
    const int* const c = kFacetVertex[f];
    const std::uint32_t i0 = number(w[c[0]]), i1 = number(w[c[1]]), i2 = number(w[c[2]]);
    m.set_tet_replacing(n, w, f, v);
    m.link(make_ref(n, f), out);
    pairs[i0 * kIds + i1] = make_ref(n, c[2]);
    pairs[i1 * kIds + i2] = make_ref(n, c[0]);
    pairs[i2 * kIds + i0] = make_ref(n, c[1]);
    made[i] = n;
    made_ids[i] = i0 | i1 << 8 | i2 << 16;
  }
  n_named_ = std::min<std::size_t>(number.count, kIds);
  return number.count < kIds;  // ids 1..count, none given twice
}

// Links each new facet through v to its partner across the boundary edge (see make_tets()),
// emptying the table as it reads; an entry found empty is an unpaired facet.
template <class Share>
void CavityInserter<Share>::link_by_ids(std::size_t nb) {
  TetMesh& m = s_.mesh;
  FacetRef* const pairs = pairs_.data();
  std::uint32_t unpaired = 0;
  auto take = [&](std::uint32_t a, std::uint32_t b) {
    const FacetRef r = pairs[b * kIds + a];
    pairs[b * kIds + a] = kNoFacet;
    unpaired |= std::uint32_t{r == kNoFacet};
    return r;
  };
  for (std::size_t i = 0; i < nb; ++i) {
    const int* const c = kFacetVertex[ref_facet(bnd_[i])];
    const std::uint32_t ids = made_ids_[i], i0 = ids & 255, i1 = (ids >> 8) & 255, i2 = ids >> 16;
    FacetRef* const links = m.neighbors(made_[i]);
    links[c[2]] = take(i0, i1);
    links[c[0]] = take(i1, i2);
    links[c[1]] = take(i2, i0);
  }
  if (unpaired != 0) throw Error(ErrorCode::kInternal, "cavity kernel: the cavity boundary is not closed");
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

template class CavityInserter<Range>;
template class CavityInserter<Slab>;

}  // namespace dt3::cavity
