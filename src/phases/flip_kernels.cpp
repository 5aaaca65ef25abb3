// flip_kernels.cpp - see flip_kernels.hpp.
#include "phases/flip_kernels.hpp"

#include "phases/conflict.hpp"

namespace dt3::flip_impl {

namespace {

bool positive_or_ghost(const DelaunayState& s, const VertexId v[4]) {
  for (int i = 0; i < 4; ++i)
    if (v[i] == kGhostVertex) return true;
  return s.pred.orient3d(s.point(v[0]), s.point(v[1]), s.point(v[2]), s.point(v[3])) ==
         Sign::kPositive;
}

// t's vertices with slot i replaced by e.
void replaced(const VertexId vt[4], int i, VertexId e, VertexId out[4]) {
  for (int k = 0; k < 4; ++k) out[k] = k == i ? e : vt[k];
}

bool try_32(const DelaunayState& s, FlipPlan& plan, const VertexId vt[4], VertexId e) {
  const TetMesh& m = s.mesh;
  const int f = plan.f;
  for (int z = 0; z < 4; ++z) {
    if (z == f) continue;
    int x = -1, y = -1;
    for (int k = 0; k < 4; ++k)
      if (k != f && k != z) (x < 0 ? x : y) = k;
    int uz = local_index(m, plan.u, vt[z]);
    TetId w = ref_tet(m.neighbor(plan.t, z));
    if (w != ref_tet(m.neighbor(plan.u, uz))) continue;  // edge (x,y) has more than 3 tets
    VertexId pv[4], qv[4];
    replaced(vt, y, e, pv);
    replaced(vt, x, e, qv);
    if (!positive_or_ghost(s, pv) || !positive_or_ghost(s, qv)) continue;
    plan.kind = k32, plan.x = static_cast<std::uint8_t>(x), plan.y = static_cast<std::uint8_t>(y);
    plan.w = w;
    return true;
  }
  return false;
}

bool try_23(const DelaunayState& s, const FlipPlan& plan, const VertexId vt[4], VertexId e) {
  for (int z = 0; z < 4; ++z) {
    if (z == plan.f) continue;
    VertexId nv[4];
    replaced(vt, z, e, nv);
    if (!positive_or_ghost(s, nv)) return false;
  }
  return true;
}

int slot_in(const VertexId* v, VertexId a) {
  int i = 0;
  while (v[i] != a) ++i;
  return i;
}

}  // namespace

// Only the facets in `mask` are tested: the others are known to be locally Delaunay (the
// inner facets of a 1-4 split or of a flip's result). A facet in the masks of both of its
// tets is tested from both sides: both find the same flip and the vote keeps one, which is
// cheaper than a lookup (a cache miss) to tell which side should test it.
FlipPlan plan_facet(const DelaunayState& s, TetId t, int f) {
  const TetMesh& m = s.mesh;
  FlipPlan plan;
  plan.t = t;
  if (facet_is_delaunay(m, s.pts.data(), s.pred, t, f)) return plan;
  FacetRef r = m.neighbor(t, f);
  plan.f = static_cast<std::uint8_t>(f);
  plan.u = ref_tet(r);
  VertexId vt[4];
  for (int k = 0; k < 4; ++k) vt[k] = m.vertex(t, k);
  VertexId e = m.vertex(plan.u, ref_facet(r));
  if (try_32(s, plan, vt, e)) return plan;
  plan.kind = try_23(s, plan, vt, e) ? k23 : kStuck;
  return plan;
}

FlipPlan plan_for(const DelaunayState& s, TetId t, unsigned mask) {
  FlipPlan plan;
  plan.t = t;
  if (s.mesh.is_dead(t)) return plan;
  for (int f = 0; f < 4; ++f) {
    if (!(mask >> f & 1u)) continue;
    FlipPlan p = plan_facet(s, t, f);
    if (p.kind == k23 || p.kind == k32) return p;
    if (p.kind == kStuck) plan = p;
  }
  return plan;
}

int touched_tets(const FlipPlan& p, TetId out[3]) {
  out[0] = p.t, out[1] = p.u, out[2] = p.w;
  return p.kind == k32 ? 3 : 2;
}

// Phase A of a 2-3: writes the three tets with their outer links still naming old facets and
// records where each old outer facet went. T_z's outer facets are z (from t) and f (from u).
void exec_23(DelaunayState& s, const FlipPlan& p, TetId fresh, Executed& ex) {
  TetMesh& m = s.mesh;
  VertexId vt[4], vu[4];
  FacetRef at[4], au[4];
  for (int k = 0; k < 4; ++k)
    vt[k] = m.vertex(p.t, k), at[k] = m.neighbor(p.t, k), vu[k] = m.vertex(p.u, k),
    au[k] = m.neighbor(p.u, k);
  const int f = p.f;
  const int g = ref_facet(at[f]);
  const VertexId e = vu[g];
  int zs[3], n = 0;
  for (int z = 0; z < 4; ++z)
    if (z != f) zs[n++] = z;
  TetId slot[4];
  slot[zs[0]] = p.t, slot[zs[1]] = p.u, slot[zs[2]] = fresh;
  ex.begin(3, 2);
  ex.old[0] = p.t, ex.old[1] = p.u;
  for (int i = 0; i < 3; ++i) {
    const int z = zs[i];
    const TetId T = slot[z];
    int uz = 0;
    while (vu[uz] != vt[z]) ++uz;
    VertexId* tv = m.tet(T);
    for (int k = 0; k < 4; ++k) tv[k] = k == z ? e : vt[k];
    FacetRef* a = m.neighbors(T);
    a[z] = at[z];
    a[f] = au[uz];
    for (int j = 0; j < 3; ++j)
      if (zs[j] != z) a[zs[j]] = make_ref(slot[zs[j]], z);
    ex.moved[0][z] = make_ref(T, z);
    ex.moved[1][uz] = make_ref(T, f);
    ex.made[i] = T;
    ex.mask[i] = static_cast<std::uint8_t>((1u << z) | (1u << f));
  }
}

void exec_32(DelaunayState& s, const FlipPlan& p, Executed& ex) {
  TetMesh& m = s.mesh;
  VertexId vt[4], vu[4], vw[4];
  FacetRef at[4], au[4], aw[4];
  for (int k = 0; k < 4; ++k) {
    vt[k] = m.vertex(p.t, k), at[k] = m.neighbor(p.t, k);
    vu[k] = m.vertex(p.u, k), au[k] = m.neighbor(p.u, k);
    vw[k] = m.vertex(p.w, k), aw[k] = m.neighbor(p.w, k);
  }
  const int f = p.f, x = p.x, y = p.y, z = 6 - f - x - y;
  const VertexId e = vu[ref_facet(at[f])];
  const TetId P = p.t, Q = p.u;
  VertexId* pv = m.tet(P);
  VertexId* qv = m.tet(Q);
  for (int k = 0; k < 4; ++k) pv[k] = k == y ? e : vt[k], qv[k] = k == x ? e : vt[k];
  // P keeps vt[x]: its outer facets are those of t, u, w opposite vt[y]; Q's, opposite vt[x].
  const int uy = slot_in(vu, vt[y]), ux = slot_in(vu, vt[x]);
  const int wy = slot_in(vw, vt[y]), wx = slot_in(vw, vt[x]);
  FacetRef* a = m.neighbors(P);
  a[y] = at[y], a[f] = au[uy], a[z] = aw[wy], a[x] = make_ref(Q, y);
  FacetRef* b = m.neighbors(Q);
  b[x] = at[x], b[f] = au[ux], b[z] = aw[wx], b[y] = make_ref(P, x);
  ex.begin(2, 3);
  ex.old[0] = p.t, ex.old[1] = p.u, ex.old[2] = p.w;
  ex.moved[0][y] = make_ref(P, y), ex.moved[1][uy] = make_ref(P, f), ex.moved[2][wy] = make_ref(P, z);
  ex.moved[0][x] = make_ref(Q, x), ex.moved[1][ux] = make_ref(Q, f), ex.moved[2][wx] = make_ref(Q, z);
  ex.made[0] = P, ex.made[1] = Q;
  ex.mask[0] = static_cast<std::uint8_t>(15u & ~(1u << x));
  ex.mask[1] = static_cast<std::uint8_t>(15u & ~(1u << y));
}

// Phase B: outer links that name a facet of a tet flipped in the same pass follow that flip's
// record; the others get their back link (the unflipped side has no other writer).
void relink(DelaunayState& s, const std::vector<Executed>& done, const Executed& ex) {
  TetMesh& m = s.mesh;
  for (int i = 0; i < ex.count; ++i)
    for (int f = 0; f < 4; ++f) {
      FacetRef mine = make_ref(ex.made[i], f);
      FacetRef r = m.link_at(mine);
      bool internal = false;
      for (int j = 0; j < ex.count; ++j) internal |= ref_tet(r) == ex.made[j];
      if (internal) continue;
      std::int32_t o = s.owner[ref_tet(r)];
      if (o >= 0)
        m.link_at(mine) = done[o].moved_facet(r);
      else
        m.link_at(r) = mine;
    }
}

}  // namespace dt3::flip_impl
