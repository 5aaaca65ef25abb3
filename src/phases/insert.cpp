// insert.cpp - one insertion round: vote, 1-4 split, redistribution.
//
// Invariants at entry and exit: the mesh is valid; every pending vertex v has loc[v] = a live
// tet that holds it; nonstrict[v] = 1 only if v lies on that tet's boundary. Within a round
// each tet is split at most once, by the pending point of highest score (nearest the
// circumcenter), ties to the lowest vertex id; a point on its tet's boundary is never picked
// (its 1-4 split would make a flat tet) and waits for a later round or the cavity fallback.
// A point outside the hull is inserted by taking over its patch of hull facets
// (insert_hull.hpp) in the same round; its vote covers the patch and the ring around it.
//
// The 1-4 split of t = (v0,v1,v2,v3) at p: child i is t with v_i replaced by p, so it keeps
// t's facet i and its outer neighbour; child 0 reuses t's slot.
//
//            v3                      child 0 = (p, v1, v2, v3)
//           /|\                      child 1 = (v0, p, v2, v3)
//          / | \        p inside     child 2 = (v0, v1, p, v3)
//         /  p  \      ---------->   child 3 = (v0, v1, v2, p)
//       v0---|---v2                  child i facet j  <->  child j facet i   (i != j)
//          \ | /                     child i facet i  <->  t's old neighbour across facet i
//            v1
#include <cstring>

#include "parallel/memory.hpp"
#include "phases/conflict.hpp"
#include "phases/insert_hull.hpp"
#include "phases/state.hpp"

namespace dt3 {

void DelaunayState::allocate(std::size_t k, std::vector<TetId>& out) {
  out.clear();
  while (out.size() < k && !free_slots.empty()) {
    out.push_back(free_slots.back());
    free_slots.pop_back();
  }
  std::size_t first = mesh.size(), extra = k - out.size();
  if (extra) {
    mesh.resize(first + extra);
    for (std::size_t i = 0; i < extra; ++i) out.push_back(static_cast<TetId>(first + i));
  }
  if (!flip_scratch) return;
  grow_to(vote, mesh.size(), std::uint64_t{0});
  grow_to(owner, mesh.size(), std::int32_t{-1});
}

TetId DelaunayState::grow(std::size_t k) {
  const std::size_t first = mesh.size();
  void* spare = mesh.spare_bytes(k);
  if (spare)
    small_pages_at_end(mesh.reserved_begin(), spare, static_cast<char*>(spare) + TetMesh::kRecordBytes * k,
                       mesh.reserved_end());
  // Fault the new records in on every thread first (page zeroing is most of a big growth);
  // resize() then only writes them.
  if (spare && k < (std::size_t{1} << 16)) {  // (one call: 0.5 us a 4 KiB page, a write 9.4)
    populate_pages(spare, TetMesh::kRecordBytes * k);
  } else if (spare) {
    constexpr std::uintptr_t kChunk = std::uintptr_t{2} << 20;  // whole huge pages per task
    const auto a = reinterpret_cast<std::uintptr_t>(spare), e = a + TetMesh::kRecordBytes * k;
    const std::uintptr_t base = a & ~(kChunk - 1);
    parallel_blocks(rt, (e - base + kChunk - 1) / kChunk, [&](std::size_t c) {
      const std::uintptr_t lo = std::max(a, base + c * kChunk), hi = std::min(e, base + (c + 1) * kChunk);
      populate_pages(reinterpret_cast<void*>(lo), hi - lo);
    });
  }
  mesh.resize(first + k);
  if (flip_scratch) {
    grow_to(vote, mesh.size(), std::uint64_t{0});
    grow_to(owner, mesh.size(), std::int32_t{-1});
  }
  return static_cast<TetId>(first);
}

namespace {

// Floating-point score, larger = better pick. Real tet: minus the lifted 4x4 determinant,
// which is (r^2 - |q - center|^2) times a positive factor common to the tet. Ghost: the
// volume of (hull facet, q), i.e. distance beyond the hull. Inexact on purpose: it only ranks.
double score(const DelaunayState& s, TetId t, const double* q) {
  const VertexId* v = s.mesh.tet(t);
  int g = s.mesh.ghost_slot(t);
  double r[4][4];
  for (int i = 0; i < 4; ++i) {
    const double* p = i == g ? q : s.point(v[i]);
    for (int k = 0; k < 3; ++k) r[i][k] = p[k] - q[k];
    r[i][3] = r[i][0] * r[i][0] + r[i][1] * r[i][1] + r[i][2] * r[i][2];
  }
  if (g >= 0) {  // volume of the tet with the ghost replaced by q: rows relative to q
    int a = (g + 1) & 3, b = (g + 2) & 3, c = (g + 3) & 3;
    double det = r[a][0] * (r[b][1] * r[c][2] - r[b][2] * r[c][1]) -
                 r[a][1] * (r[b][0] * r[c][2] - r[b][2] * r[c][0]) +
                 r[a][2] * (r[b][0] * r[c][1] - r[b][1] * r[c][0]);
    return (g & 1) ? -det : det;  // sign of moving q from slot g to the front
  }
  auto m3 = [&](int i, int j, int k, int x, int y, int z) {
    return r[i][x] * (r[j][y] * r[k][z] - r[j][z] * r[k][y]) -
           r[i][y] * (r[j][x] * r[k][z] - r[j][z] * r[k][x]) +
           r[i][z] * (r[j][x] * r[k][y] - r[j][y] * r[k][x]);
  };
  // Laplace expansion along the lift column.
  double det = -r[0][3] * m3(1, 2, 3, 0, 1, 2) + r[1][3] * m3(0, 2, 3, 0, 1, 2) -
               r[2][3] * m3(0, 1, 3, 0, 1, 2) + r[3][3] * m3(0, 1, 2, 0, 1, 2);
  return -det;
}

// Key = round stamp (8 bits) | score (the top 24 bits of the float, made unsigned-ordered)
// | ~v, so that the lowest id wins a tie. A key of this round beats every key left from an
// earlier round (and every value the flip passes leave, all below 2^32), so the vote array
// needs no reset between rounds; when the stamp wraps it is cleared once (next_vote_stamp).
std::uint64_t vote_key(const DelaunayState& s, VertexId v) {
  std::uint32_t bits = 0;
  if (s.rule == InsertionRule::kCircumcenter) {
    float f = static_cast<float>(score(s, s.loc[v], s.point(v)));
    std::memcpy(&bits, &f, 4);
    bits = (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
  }
  return (std::uint64_t{s.vote_stamp} << 56) | (std::uint64_t{bits >> 8} << 32) |
         std::uint32_t(~v);
}

void next_vote_stamp(DelaunayState& s) {
  if (++s.vote_stamp != 0) return;
  parallel_for(s.rt, s.vote.size(), [&](std::size_t t) { s.vote[t] = 0; });
  s.vote_stamp = 1;
}

// Strictly inside all four facet planes of a real tet.
bool strictly_inside(const DelaunayState& s, TetId t, const double* q) {
  for (int i = 0; i < 4; ++i)
    if (orient_replaced(s.mesh, s.pts.data(), s.pred, t, i, q) != Sign::kPositive) return false;
  return true;
}

struct Split {
  TetId child[4];
};

void split_kernel(TetMesh& mesh, const Split& sp, VertexId p) {
  const TetId t = sp.child[0];
  VertexId v[4];
  FacetRef ext[4];
  for (int i = 0; i < 4; ++i) v[i] = mesh.vertex(t, i), ext[i] = mesh.neighbor(t, i);
  for (int i = 0; i < 4; ++i) {
    VertexId* c = mesh.tet(sp.child[i]);
    for (int k = 0; k < 4; ++k) c[k] = k == i ? p : v[k];
    FacetRef* a = mesh.neighbors(sp.child[i]);
    for (int j = 0; j < 4; ++j) a[j] = j == i ? ext[i] : make_ref(sp.child[j], i);
  }
}

// Child i's outer facet still names the old neighbour (u, h); if u split too, its facet h now
// belongs to u's child h. Only the side that did not split gets its back link written here.
void relink_kernel(TetMesh& mesh, const std::vector<std::int32_t>& owner,
                   const std::vector<Split>& splits, const Split& sp) {
  for (int i = 0; i < 4; ++i) {
    FacetRef mine = make_ref(sp.child[i], i);
    FacetRef r = mesh.link_at(mine);
    std::int32_t w = owner[ref_tet(r)];
    if (w >= 0) {
      mesh.link_at(mine) = make_ref(splits[w].child[ref_facet(r)], ref_facet(r));
    } else {
      mesh.link_at(r) = mine;
    }
  }
}

// The child of a split tet that holds q (three orient3d: a knock-out between children, each
// test across the internal facet that separates two of them).
TetId relocate_in_split(const DelaunayState& s, const Split& sp, const double* q) {
  const TetMesh& m = s.mesh;
  const double* pts = s.pts.data();
  // The children of a ghost keep the ghost in its slot g, except child g, the real one.
  int g = m.ghost_slot(sp.child[0]);
  if (g < 0 && m.ghost_slot(sp.child[1]) == 0) g = 0;
  if (g >= 0) {  // ghost split: the real child g, unless q is beyond one of its new faces
    for (int i = 0; i < 4; ++i)
      if (i != g && orient_replaced(m, pts, s.pred, sp.child[g], i, q) == Sign::kNegative)
        return sp.child[i];
    return sp.child[g];
  }
  auto side = [&](int i, int j) {  // which of children i, j keeps q
    return orient_replaced(m, pts, s.pred, sp.child[i], j, q) != Sign::kNegative ? i : j;
  };
  int a = side(0, 1), b = side(2, 3);
  return sp.child[side(a, b)];
}

}  // namespace

namespace {

// Votes: a point inside the hull on its tet, a point outside on every ghost of its patch and
// its ring. Returns the winners, in id order: split (inside) and hull (outside) ones apart.
void vote(DelaunayState& s, std::vector<VertexId>& split_w, std::vector<VertexId>& hull_w) {
  const std::size_t np = s.pending.size();
  auto each_ghost = [](const HullPatch& hp, auto&& f) {
    for (int j = 0; j < hp.size; ++j) f(hp.ghost[j]);
    for (int j = 0; j < hp.rings; ++j) f(hp.ring[j]);
  };
  next_vote_stamp(s);
  parallel_for(s.rt, np, [&](std::size_t i) {
    VertexId v = s.pending[i];
    HullPatch hp;
    if (!s.mesh.is_ghost(s.loc[v])) {
      if (!s.nonstrict[v]) atomic_max(s.vote[s.loc[v]], vote_key(s, v));
    } else if (hull_patch(s, s.loc[v], s.point(v), hp)) {
      const std::uint64_t key = vote_key(s, v);
      each_ghost(hp, [&](TetId g) { atomic_max(s.vote[g], key); });
    }
  });
  // A winner on its tet's boundary gives up its turn and is marked, so the tet can pick
  // another point next round; a point outside wins only with its whole patch and ring.
  std::vector<std::uint8_t> won(np);
  parallel_for(s.rt, np, [&](std::size_t i) {
    VertexId v = s.pending[i];
    TetId t = s.loc[v];
    won[i] = 0;
    if (std::uint32_t(s.vote[t]) != std::uint32_t(~v)) return;
    if (s.mesh.is_ghost(t)) {
      HullPatch hp;
      if (!hull_patch(s, t, s.point(v), hp)) return;
      bool all = true;
      each_ghost(hp, [&](TetId g) { all &= std::uint32_t(s.vote[g]) == std::uint32_t(~v); });
      won[i] = all ? 2 : 0;
    } else if (strictly_inside(s, t, s.point(v))) {
      won[i] = 1;
    } else {
      s.nonstrict[v] = 1;
    }
  });
  compact(s.rt, np, [&](std::size_t i) { return won[i] == 1; },
          [&](std::size_t i) { return s.pending[i]; }, split_w, s.scan);
  compact(s.rt, np, [&](std::size_t i) { return won[i] == 2; },
          [&](std::size_t i) { return s.pending[i]; }, hull_w, s.scan);
}

// Points of consumed tets move to the made tets that hold them.
void relocate_round(DelaunayState& s, const std::vector<Split>& splits,
                    const std::vector<HullPatch>& patches, const std::vector<TetId>& slots,
                    const std::vector<std::uint32_t>& edge_at, std::size_t hull_base) {
  parallel_for(s.rt, s.pending.size(), [&](std::size_t i) {
    VertexId v = s.pending[i];
    TetId t = s.loc[v];
    if (t == kInserted || s.owner[t] == -1) return;
    if (s.owner[t] >= 0) {
      s.loc[v] = relocate_in_split(s, splits[s.owner[t]], s.point(v));
      s.nonstrict[v] = 0;
      return;
    }
    const std::size_t j = static_cast<std::size_t>(-2 - s.owner[t]);
    TetId cands[kMaxPatch + kMaxHorizon];
    int n = 0;
    for (int g = 0; g < patches[j].size; ++g) cands[n++] = patches[j].ghost[g];
    for (int e = 0; e < patches[j].edges; ++e) cands[n++] = slots[hull_base + edge_at[j] + e];
    bool boundary = false;
    s.loc[v] = locate(s, cands, n, s.point(v), &boundary);
    s.nonstrict[v] = boundary;
  });
}

}  // namespace

std::size_t insertion_round(DelaunayState& s, ActiveSet& touched) {
  std::vector<VertexId> winners, hull_w;
  vote(s, winners, hull_w);
  const std::size_t k = winners.size(), kh = hull_w.size();
  if (k + kh == 0) return 0;
  std::vector<HullPatch> patches(kh);
  parallel_for(s.rt, kh, [&](std::size_t j) {
    hull_patch(s, s.loc[hull_w[j]], s.point(hull_w[j]), patches[j]);
  });
  std::vector<std::uint32_t> edge_at;
  const std::size_t edges = exclusive_scan(
      s.rt, kh, [&](std::size_t j) { return static_cast<std::uint32_t>(patches[j].edges); }, edge_at);
  std::vector<TetId> slots;
  s.allocate(3 * k + edges, slots);
  std::vector<Split> splits(k);
  parallel_for(s.rt, k, [&](std::size_t w) {
    TetId t = s.loc[winners[w]];
    splits[w] = {{t, slots[3 * w], slots[3 * w + 1], slots[3 * w + 2]}};
    s.owner[t] = static_cast<std::int32_t>(w);
  });
  parallel_for(s.rt, kh, [&](std::size_t j) {  // below -1: the patch of hull winner j
    for (int g = 0; g < patches[j].size; ++g) s.owner[patches[j].ghost[g]] = -2 - static_cast<std::int32_t>(j);
  });
  parallel_for(s.rt, k, [&](std::size_t w) { split_kernel(s.mesh, splits[w], winners[w]); });
  parallel_for(s.rt, kh, [&](std::size_t j) {
    insert_hull_point(s, hull_w[j], patches[j], &slots[3 * k + edge_at[j]]);
  });
  parallel_for(s.rt, k, [&](std::size_t w) { relink_kernel(s.mesh, s.owner, splits, splits[w]); });
  parallel_for(s.rt, k, [&](std::size_t w) { s.loc[winners[w]] = kInserted; });
  parallel_for(s.rt, kh, [&](std::size_t j) { s.loc[hull_w[j]] = kInserted; });
  relocate_round(s, splits, patches, slots, edge_at, 3 * k);
  parallel_for(s.rt, k, [&](std::size_t w) { s.owner[splits[w].child[0]] = -1; });
  parallel_for(s.rt, kh, [&](std::size_t j) {
    for (int g = 0; g < patches[j].size; ++g) s.owner[patches[j].ghost[g]] = -1;
  });
  BigVector<VertexId> rest;
  compact(
      s.rt, s.pending.size(), [&](std::size_t i) { return s.loc[s.pending[i]] != kInserted; },
      [&](std::size_t i) { return s.pending[i]; }, rest, s.scan);
  s.pending.swap(rest);
  // The inner facets of a split are locally Delaunay (p lies inside t's circumsphere, so
  // child i's sphere leaves out v_i on its side), so each child tests only its outer facet i.
  // The fan of a hull insertion is not Delaunay in general: its tets test every facet.
  touched.split_entries = 4 * k;
  touched.tets.resize(4 * k);
  touched.masks.resize(4 * k);
  parallel_for(s.rt, k, [&](std::size_t w) {
    for (int i = 0; i < 4; ++i)
      touched.tets[4 * w + i] = splits[w].child[i], touched.masks[4 * w + i] = std::uint8_t(1u << i);
  });
  for (std::size_t j = 0; j < kh; ++j) {
    for (int g = 0; g < patches[j].size; ++g) touched.tets.push_back(patches[j].ghost[g]);
    for (int e = 0; e < patches[j].edges; ++e) touched.tets.push_back(slots[3 * k + edge_at[j] + e]);
  }
  touched.masks.resize(touched.tets.size(), 15);
  return k + kh;
}

}  // namespace dt3
