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

// Signs of t with facet slot z replaced by e, each computed at most once per plan: a 3-2 on
// the edge opposite z needs those of the edge's two ends, a 2-3 (or 4-4) all three.
class Sides {
 public:
  Sides(const DelaunayState& s, const VertexId* vt, VertexId e) : s_(s), vt_(vt), e_(e) {}
  Sign operator()(int z) {
    if (!(known_ >> z & 1u)) sign_[z] = compute(z), known_ |= 1u << z;
    return sign_[z];
  }

 private:
  Sign compute(int z) const {
    VertexId nv[4];
    replaced(vt_, z, e_, nv);
    for (int k = 0; k < 4; ++k)
      if (nv[k] == kGhostVertex) return Sign::kPositive;  // ghosts are positive by construction
    return s_.pred.orient3d(s_.point(nv[0]), s_.point(nv[1]), s_.point(nv[2]), s_.point(nv[3]));
  }
  const DelaunayState& s_;
  const VertexId* vt_;
  VertexId e_;
  unsigned known_ = 0;
  Sign sign_[4];
};

bool try_32(const DelaunayState& s, FlipPlan& plan, const VertexId vt[4], Sides& side) {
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
    // P = t with y -> e, Q = t with x -> e.
    if (side(y) != Sign::kPositive || side(x) != Sign::kPositive) continue;
    plan.kind = k32, plan.x = static_cast<std::uint8_t>(x), plan.y = static_cast<std::uint8_t>(y);
    plan.w = w;
    return true;
  }
  return false;
}

// Apex across facet h of tet t.
VertexId apex_across(const TetMesh& m, TetId t, int h) {
  FacetRef r = m.neighbor(t, h);
  return m.vertex(ref_tet(r), ref_facet(r));
}

// The 4-4 when t with z -> e is flat: the apexes across the two facets through edge (x,y)
// opposite z must agree (edge degree 4) and C, D must be positive (A, B are already known).
bool try_44(const DelaunayState& s, FlipPlan& plan, const VertexId vt[4], VertexId e, int z) {
  const TetMesh& m = s.mesh;
  int x = -1, y = -1;
  for (int k = 0; k < 4; ++k)
    if (k != plan.f && k != z) (x < 0 ? x : y) = k;
  TetId w1 = ref_tet(m.neighbor(plan.t, z));
  int uz = local_index(m, plan.u, vt[z]);
  TetId w2 = ref_tet(m.neighbor(plan.u, uz));
  VertexId g = apex_across(m, plan.t, z);
  if (g != apex_across(m, plan.u, uz)) return false;
  VertexId vw[4], cv[4], dv[4];
  for (int k = 0; k < 4; ++k) vw[k] = m.vertex(w1, k);
  replaced(vw, local_index(m, w1, vt[x]), e, cv);
  replaced(vw, local_index(m, w1, vt[y]), e, dv);
  if (!positive_or_ghost(s, cv) || !positive_or_ghost(s, dv)) return false;
  plan.kind = k44, plan.x = static_cast<std::uint8_t>(x), plan.y = static_cast<std::uint8_t>(y);
  plan.w = w1, plan.v = w2;
  return true;
}

// 2-3 when all three tets t with z -> e (z a vertex of the facet) are positive; 4-4 when
// exactly one is flat and the others positive; else the facet is stuck.
std::uint8_t try_23_or_44(const DelaunayState& s, FlipPlan& plan, const VertexId vt[4],
                          VertexId e, Sides& side) {
  int flat = -1;
  for (int z = 0; z < 4; ++z) {
    if (z == plan.f) continue;
    const Sign o = side(z);
    if (o == Sign::kNegative || (o == Sign::kZero && flat >= 0)) return kStuck;
    if (o == Sign::kZero) flat = z;
  }
  if (flat < 0) return k23;
  return try_44(s, plan, vt, e, flat) ? k44 : kStuck;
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
  Sides side(s, vt, e);
  if (try_32(s, plan, vt, side)) return plan;
  plan.kind = try_23_or_44(s, plan, vt, e, side);
  return plan;
}

FlipPlan plan_for(const DelaunayState& s, TetId t, unsigned mask) {
  FlipPlan plan;
  plan.t = t;
  if (s.mesh.is_dead(t)) return plan;
  for (int f = 0; f < 4; ++f) {
    if (!(mask >> f & 1u)) continue;
    FlipPlan p = plan_facet(s, t, f);
    if (flips(p.kind)) return p;
    if (p.kind == kStuck) plan = p;
  }
  return plan;
}

int touched_tets(const FlipPlan& p, TetId out[4]) {
  out[0] = p.t, out[1] = p.u, out[2] = p.w, out[3] = p.v;
  return p.kind == k32 ? 3 : p.kind == k44 ? 4 : 2;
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

// A 4-4 rewrites its four slots in place: A in t, B in u, C in w1, D in w2. Outer facets
// (each from the old tet named): A opposite e <- t's opposite x, A opposite d <- u's opposite
// x; B the same with y; C opposite e <- w1's opposite x, C opposite d <- w2's opposite x; D
// the same with y. Inner: A|B on (z,d,e), C|D on (d,e,g), A|C on (y,d,e), B|D on (x,d,e).
void exec_44(DelaunayState& s, const FlipPlan& p, Executed& ex) {
  TetMesh& m = s.mesh;
  VertexId vt[4], vu[4], v1[4], v2[4];
  FacetRef at[4], au[4], a1[4], a2[4];
  for (int k = 0; k < 4; ++k) {
    vt[k] = m.vertex(p.t, k), at[k] = m.neighbor(p.t, k);
    vu[k] = m.vertex(p.u, k), au[k] = m.neighbor(p.u, k);
    v1[k] = m.vertex(p.w, k), a1[k] = m.neighbor(p.w, k);
    v2[k] = m.vertex(p.v, k), a2[k] = m.neighbor(p.v, k);
  }
  const int f = p.f, x = p.x, y = p.y, z = 6 - f - x - y;
  const VertexId e = vu[ref_facet(at[f])], d = vt[f];
  const int ux = slot_in(vu, vt[x]), uy = slot_in(vu, vt[y]);
  const int wx = slot_in(v1, vt[x]), wy = slot_in(v1, vt[y]), wd = slot_in(v1, d);
  const int wg = 6 - wx - wy - wd;
  const int vx = slot_in(v2, vt[x]), vy = slot_in(v2, vt[y]);
  const TetId A = p.t, B = p.u, C = p.w, D = p.v;
  VertexId* av = m.tet(A);
  VertexId* bv = m.tet(B);
  VertexId* cv = m.tet(C);
  VertexId* dv = m.tet(D);
  for (int k = 0; k < 4; ++k) {
    av[k] = k == x ? e : vt[k], bv[k] = k == y ? e : vt[k];
    cv[k] = k == wx ? e : v1[k], dv[k] = k == wy ? e : v1[k];
  }
  FacetRef* a = m.neighbors(A);
  a[x] = at[x], a[f] = au[ux], a[y] = make_ref(B, x), a[z] = make_ref(C, wg);
  FacetRef* b = m.neighbors(B);
  b[y] = at[y], b[f] = au[uy], b[x] = make_ref(A, y), b[z] = make_ref(D, wg);
  FacetRef* c = m.neighbors(C);
  c[wx] = a1[wx], c[wd] = a2[vx], c[wg] = make_ref(A, z), c[wy] = make_ref(D, wx);
  FacetRef* dd = m.neighbors(D);
  dd[wy] = a1[wy], dd[wd] = a2[vy], dd[wg] = make_ref(B, z), dd[wx] = make_ref(C, wy);
  ex.begin(4, 4);
  ex.old[0] = p.t, ex.old[1] = p.u, ex.old[2] = p.w, ex.old[3] = p.v;
  ex.moved[0][x] = make_ref(A, x), ex.moved[1][ux] = make_ref(A, f);
  ex.moved[0][y] = make_ref(B, y), ex.moved[1][uy] = make_ref(B, f);
  ex.moved[2][wx] = make_ref(C, wx), ex.moved[3][vx] = make_ref(C, wd);
  ex.moved[2][wy] = make_ref(D, wy), ex.moved[3][vy] = make_ref(D, wd);
  ex.made[0] = A, ex.made[1] = B, ex.made[2] = C, ex.made[3] = D;
  // Every facet is tested again: the inner ones too (the flip is rare, and this keeps the
  // argument that no non-Delaunay facet goes untested free of the degenerate geometry).
  for (auto& k : ex.mask) k = 15;
}

// Phase B: outer links that name a facet of a tet flipped in the same pass follow that flip's
// record; the others get their back link (the unflipped side has no other writer).
void relink(DelaunayState& s, const std::vector<Executed>& done, const Executed& ex) {
  TetMesh& m = s.mesh;
  for (int i = 0; i < ex.count; ++i)
    for (int f = 0; f < 4; ++f) {
      FacetRef mine = make_ref(ex.made[i], f);
      FacetRef r = m.link_at(mine);
      if (ex.made_here(ref_tet(r))) continue;
      std::int32_t o = s.owner[ref_tet(r)];
      if (o >= 0)
        m.link_at(mine) = done[o].moved_facet(r);
      else
        m.link_at(r) = mine;
    }
}

}  // namespace dt3::flip_impl
