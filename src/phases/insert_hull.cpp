// insert_hull.cpp - see insert_hull.hpp.
//
// Why a patch and not a ghost 1-4 split: a point outside the hull that sees several hull
// facets cannot be inserted by splitting one ghost (the new hull would not be convex), and
// waiting until it sees a single facet deadlocks near flat parts of the hull (every point
// there sees several). Claiming the whole patch, and its ring, in the vote keeps insertions of
// one round apart: two winners touch disjoint ghosts, and their new tets cannot overlap - the
// tet (F, p) lies inside the plane of every facet p does not see, among them every facet of
// the other winner's patch, while the other winner's tets lie beyond one of those.
//
//   patch ghost g = (a, b, c, inf)  ->  R_g = (a, b, c, p), same slot, same links
//   horizon facet f of g (edge e)   ->  ghost N_e = (outward facet f of R_g, inf)
//   N_e facet 3 <-> R_g facet f;  N_e facet opposite p <-> the ring ghost across e;
//   N_e facets opposite an end of e <-> the N of the other horizon edge at the other end.
#include "phases/insert_hull.hpp"

#include <algorithm>
#include <utility>

#include "phases/conflict.hpp"

namespace dt3 {

namespace {

bool sees(const DelaunayState& s, TetId ghost, const double* q) {
  return orient_replaced(s.mesh, s.pts.data(), s.pred, ghost, s.mesh.ghost_slot(ghost), q) ==
         Sign::kPositive;
}

template <class T, int N>
bool contains(const T (&a)[N], int n, T x) {
  for (int i = 0; i < n; ++i)
    if (a[i] == x) return true;
  return false;
}

}  // namespace

bool hull_patch(const DelaunayState& s, TetId t, const double* q, HullPatch& p) {
  const TetMesh& m = s.mesh;
  p.ghost[0] = t, p.size = 1, p.edges = 0, p.rings = 0;
  for (int i = 0; i < p.size; ++i) {
    const TetId g = p.ghost[i];
    const int gs = m.ghost_slot(g);
    for (int f = 0; f < 4; ++f) {
      if (f == gs) continue;
      const TetId u = ref_tet(m.neighbor(g, f));
      if (contains(p.ghost, p.size, u)) continue;
      if (!contains(p.ring, p.rings, u) && sees(s, u, q)) {
        if (p.size == kMaxPatch) return false;
        p.ghost[p.size++] = u;
        continue;
      }
      if (p.edges == kMaxHorizon) return false;
      p.horizon[p.edges++] = make_ref(g, f);
      if (!contains(p.ring, p.rings, u)) p.ring[p.rings++] = u;
    }
  }
  return true;
}

void insert_hull_point(DelaunayState& s, VertexId p, const HullPatch& hp, const TetId* fresh) {
  TetMesh& m = s.mesh;
  for (int i = 0; i < hp.size; ++i) m.tet(hp.ghost[i])[m.ghost_slot(hp.ghost[i])] = p;
  std::pair<VertexId, FacetRef> around[2 * kMaxHorizon];  // (shared end, facet) to pair up
  int na = 0;
  for (int k = 0; k < hp.edges; ++k) {
    const TetId g = ref_tet(hp.horizon[k]);
    const int f = ref_facet(hp.horizon[k]);
    const TetId n = fresh[k];
    const FacetRef ring_side = m.neighbor(g, f);
    const VertexId* r = m.tet(g);
    VertexId* nv = m.tet(n);
    for (int j = 0; j < 3; ++j) nv[j] = r[kFacetVertex[f][j]];
    nv[3] = kGhostVertex;
    m.link(make_ref(n, 3), make_ref(g, f));
    for (int j = 0; j < 3; ++j) {
      if (nv[j] == p) {
        m.link(make_ref(n, j), ring_side);
      } else {  // the facet opposite this end holds the other end, p and the infinite vertex
        VertexId other = kGhostVertex;
        for (int i = 0; i < 3; ++i)
          if (i != j && nv[i] != p) other = nv[i];
        around[na++] = {other, make_ref(n, j)};
      }
    }
  }
  std::sort(around, around + na);
  for (int k = 0; k + 1 < na; k += 2) m.link(around[k].second, around[k + 1].second);
}

}  // namespace dt3
