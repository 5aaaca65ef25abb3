// cavity.cpp - point location, and Bowyer-Watson insertion of the points that never lay
// strictly inside a tet.
//
// A point on a facet or an edge of the tet that holds it cannot be inserted by a 1-4 split
// (one child would be flat). Once the mesh is exactly Delaunay (after the repair) such points
// are inserted one by one into their cavity: the tets in conflict with the point (conflict.hpp).
// Under the symbolic perturbation no cavity boundary facet is coplanar with the point (a
// coplanar facet inside the point's circle puts both of its tets in conflict), so every new tet
// is positive. Invariant: the mesh is the perturbed Delaunay triangulation of the inserted
// vertices before and after each insertion.
#include <algorithm>
#include <utility>

#include "dt3/error.hpp"
#include "phases/conflict.hpp"
#include "phases/state.hpp"

namespace dt3 {

namespace {

bool holds(const DelaunayState& s, TetId t, const double* q, bool* boundary) {
  int g = s.mesh.ghost_slot(t);
  *boundary = false;
  if (g >= 0) return orient_replaced(s.mesh, s.pts.data(), s.pred, t, g, q) == Sign::kPositive;
  for (int i = 0; i < 4; ++i) {
    Sign o = orient_replaced(s.mesh, s.pts.data(), s.pred, t, i, q);
    if (o == Sign::kNegative) return false;
    *boundary |= o == Sign::kZero;
  }
  return true;
}

constexpr TetId kNotFound = 0xFFFFFFFFu;

// Visibility walk, stochastic: it leaves by a facet q is beyond, chosen by a hash of the step
// among all such facets, because a walk that always prefers the same facets can cycle forever
// on a mesh that is not yet Delaunay (seen at 20M points). Deterministic all the same; the
// step limit and the scan in locate() stay as the last resort. Each real tet costs at most
// three orient3d: one pass gives both the answer and the exits, and the facet it entered by
// is skipped, since q lies strictly on its inner side (it was strictly beyond it from the
// other side; not so after leaving a ghost, where q may lie on the hull plane).
TetId walk(const DelaunayState& s, TetId t, const double* q, bool* boundary) {
  const TetMesh& m = s.mesh;
  std::uint64_t h = 0x9E3779B97F4A7C15ull ^ t;
  int from = -1;
  for (std::uint32_t step = 0; step < (1u << 16); ++step) {
    const int g = m.ghost_slot(t);
    if (g >= 0) {
      if (orient_replaced(m, s.pts.data(), s.pred, t, g, q) == Sign::kPositive) {
        *boundary = false;
        return t;
      }
      t = ref_tet(m.neighbor(t, g)), from = -1;
      continue;
    }
    int exits[4], n = 0;
    bool zero = false;
    for (int i = 0; i < 4; ++i) {
      if (i == from) continue;
      const Sign o = orient_replaced(m, s.pts.data(), s.pred, t, i, q);
      if (o == Sign::kNegative) exits[n++] = i;
      zero |= o == Sign::kZero;
    }
    if (n == 0) {
      *boundary = zero;
      return t;
    }
    h ^= h << 13, h ^= h >> 7, h ^= h << 17;  // xorshift64
    const FacetRef r = m.neighbor(t, exits[h % static_cast<std::uint64_t>(n)]);
    t = ref_tet(r), from = ref_facet(r);
  }
  return kNotFound;
}

}  // namespace

TetId locate(const DelaunayState& s, const TetId* cands, int k, const double* q, bool* on_boundary) {
  for (int i = 0; i < k; ++i)
    if (holds(s, cands[i], q, on_boundary)) return cands[i];
  TetId t = walk(s, cands[0], q, on_boundary);
  if (t != kNotFound) {
    s.located_by_walk.fetch_add(1, std::memory_order_relaxed);
    return t;
  }
  s.located_by_scan.fetch_add(1, std::memory_order_relaxed);
  for (TetId u = 0; u < s.mesh.size(); ++u)
    if (!s.mesh.is_dead(u) && holds(s, u, q, on_boundary)) return u;
  throw Error(ErrorCode::kInternal, "point location failed: no tet holds a point");
}

namespace {

struct Cavity {
  std::vector<TetId> tets;
  std::vector<FacetRef> boundary;  // facets of cavity tets whose neighbour is not in conflict
  std::vector<std::uint32_t> mark; // per tet: stamp of the insertion that visited it
  std::vector<std::pair<std::uint64_t, FacetRef>> edges;  // (edge key, new facet) to pair up
  std::uint32_t stamp = 0;
};

void grow_cavity(const DelaunayState& s, TetId start, const double* q, Cavity& c) {
  const TetMesh& m = s.mesh;
  if (c.mark.size() < m.size()) c.mark.resize(m.size(), 0);
  ++c.stamp;
  c.tets.assign(1, start);
  c.boundary.clear();
  c.mark[start] = c.stamp;
  for (std::size_t i = 0; i < c.tets.size(); ++i) {
    TetId t = c.tets[i];
    for (int f = 0; f < 4; ++f) {
      TetId u = ref_tet(m.neighbor(t, f));
      if (c.mark[u] == c.stamp) continue;  // in the cavity already
      if (in_conflict(m, s.pts.data(), s.pred, u, q)) {
        c.mark[u] = c.stamp;
        c.tets.push_back(u);
      } else {
        c.boundary.push_back(make_ref(t, f));
      }
    }
  }
}

// Replaces the cavity by one tet per boundary facet, each = the cavity tet behind the facet
// with its far vertex replaced by v. Returns one new tet.
TetId fill_cavity(DelaunayState& s, VertexId v, Cavity& c) {
  TetMesh& m = s.mesh;
  const std::size_t nb = c.boundary.size();
  std::vector<TetId> slots(c.tets.begin(), c.tets.begin() + std::min(nb, c.tets.size()));
  if (nb > slots.size()) {
    std::vector<TetId> more;
    s.allocate(nb - slots.size(), more);
    slots.insert(slots.end(), more.begin(), more.end());
  }
  struct Made {
    VertexId vert[4];
    FacetRef outer;
    int f;
  };
  std::vector<Made> made(nb);
  for (std::size_t i = 0; i < nb; ++i) {  // read everything before any slot is overwritten
    TetId t = ref_tet(c.boundary[i]);
    int f = ref_facet(c.boundary[i]);
    for (int k = 0; k < 4; ++k) made[i].vert[k] = k == f ? v : m.vertex(t, k);
    made[i].outer = m.neighbor(t, f);
    made[i].f = f;
    // Cheap insurance against a cavity that is not star-shaped (a bug, never the input): a
    // real tet the point cannot see would come out flat or inverted.
    const int g = m.ghost_slot(t);
    const bool real = g < 0 || g == f;  // a ghost's hull facet gives a real tet
    if (real && orient_replaced(m, s.pts.data(), s.pred, t, f, s.point(v)) != Sign::kPositive)
      throw Error(ErrorCode::kInternal, "cavity insertion: a new tet would not be positive");
  }
  // The new tets meet in pairs across the edges of the cavity's boundary: sort the facets
  // by edge and link neighbours in the sorted order (a hash map costs more at this size).
  c.edges.clear();
  for (std::size_t i = 0; i < nb; ++i) {
    TetId n = slots[i];
    m.set_tet(n, made[i].vert[0], made[i].vert[1], made[i].vert[2], made[i].vert[3]);
    m.link(make_ref(n, made[i].f), made[i].outer);
    for (int g = 0; g < 4; ++g) {
      if (g == made[i].f) continue;
      // Facet g holds v and the edge of the boundary facet opposite local vertex g.
      VertexId a = kGhostVertex, b = kGhostVertex;
      bool first = true;
      for (int k = 0; k < 4; ++k)
        if (k != g && k != made[i].f) (first ? a : b) = made[i].vert[k], first = false;
      c.edges.push_back({edge_key(a, b), make_ref(n, g)});
    }
  }
  if (!link_edge_pairs(m, c.edges))
    throw Error(ErrorCode::kInternal, "cavity insertion: the cavity boundary is not closed");
  for (std::size_t i = nb; i < c.tets.size(); ++i) {
    m.kill(c.tets[i]);
    s.free_slots.push_back(c.tets[i]);
  }
  return slots[0];
}

}  // namespace

std::size_t insert_remaining(DelaunayState& s) {
  Cavity c;
  std::size_t inserted = 0;
  TetId hint = 0;
  while (s.mesh.is_dead(hint)) ++hint;
  for (VertexId v : s.pending) {
    const double* q = s.point(v);
    bool boundary = false;
    // The point's own tet from the rounds is usually still there (cavities are small and
    // local) and is much nearer than the last insertion, which may be across the mesh.
    TetId start = s.loc[v] < s.mesh.size() && !s.mesh.is_dead(s.loc[v]) ? s.loc[v] : hint;
    TetId t = locate(s, &start, 1, q, &boundary);
    grow_cavity(s, t, q, c);
    hint = fill_cavity(s, v, c);
    s.loc[v] = kInserted;
    ++inserted;
  }
  s.pending.clear();
  return inserted;
}

}  // namespace dt3
