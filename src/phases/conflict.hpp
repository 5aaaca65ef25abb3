// conflict.hpp - "is point q in conflict with tet t", the one Delaunay test every phase uses.
//
// A real tet is in conflict with q when q lies inside its circumsphere under dt3's symbolic
// perturbation (predicates.hpp), which never ties. A ghost tet (hull facet F plus the infinite
// vertex) is in conflict with q when q lies strictly beyond F; when q is exactly on F's plane
// the answer is that of the real tet behind F (its circumsphere meets the plane in F's
// circumcircle, so this is the perturbed in-circle test of F, the same from either side).
// A facet is locally Delaunay when the apex of either side is not in conflict with the other
// side; a facet between a real and a ghost tet is always locally Delaunay.
#pragma once

#include <algorithm>

#include "mesh/tet_mesh.hpp"
#include "predicates/predicates.hpp"

// The conflict test runs about fifty times per inserted point; GCC stopped inlining it into
// the cavity search once that became a lambda (a call per test, 3% of the run).
#if defined(__GNUC__)
#define DT3_HOT_INLINE inline __attribute__((always_inline))
#else
#define DT3_HOT_INLINE inline
#endif

namespace dt3 {

inline const double* point_of(const double* pts, VertexId v) { return pts + 3 * std::size_t{v}; }

// orient3d of tet t with the vertex in slot i replaced by q (q on the inner side of facet i
// gives kPositive).
inline Sign orient_replaced(const TetMesh& mesh, const double* pts, const Predicates& pred,
                            TetId t, int i, const double* q, Predicates::Tally& tally) {
  // Without a branch (which slot is replaced is a coin toss in a walk): all four looked up,
  // slot i's as vertex 0 (it may be the infinite vertex, with no point), then replaced.
  VertexId w[4];
  std::copy_n(mesh.tet(t), 4, w);
  w[i] = 0;
  const double* p[4] = {point_of(pts, w[0]), point_of(pts, w[1]), point_of(pts, w[2]), point_of(pts, w[3])};
  p[i] = q;
  return pred.orient3d(p[0], p[1], p[2], p[3], tally);
}
inline Sign orient_replaced(const TetMesh& mesh, const double* pts, const Predicates& pred,
                            TetId t, int i, const double* q) {
  Predicates::Tally tally;
  const Sign s = orient_replaced(mesh, pts, pred, t, i, q, tally);
  Predicates::count_static(tally);
  return s;
}

DT3_HOT_INLINE bool in_conflict(const TetMesh& mesh, const double* pts, const Predicates& pred, TetId t,
                        const double* q) {
  int g = mesh.ghost_slot(t);
  if (g < 0) {
    const VertexId* v = mesh.tet(t);
    return pred.insphere(point_of(pts, v[0]), point_of(pts, v[1]), point_of(pts, v[2]),
                         point_of(pts, v[3]), q) == Sign::kPositive;
  }
  Sign s = orient_replaced(mesh, pts, pred, t, g, q);
  if (s != Sign::kZero) return s == Sign::kPositive;
  TetId real = ref_tet(mesh.neighbor(t, g));
  const VertexId* v = mesh.tet(real);
  return pred.insphere(point_of(pts, v[0]), point_of(pts, v[1]), point_of(pts, v[2]),
                       point_of(pts, v[3]), q) == Sign::kPositive;
}

// True iff facet f of tet t is locally Delaunay.
inline bool facet_is_delaunay(const TetMesh& mesh, const double* pts, const Predicates& pred,
                              TetId t, int f) {
  FacetRef r = mesh.neighbor(t, f);
  TetId u = ref_tet(r);
  bool gt = mesh.is_ghost(t), gu = mesh.is_ghost(u);
  if (gt != gu) return true;
  VertexId e = mesh.vertex(u, ref_facet(r));
  if (e == kGhostVertex) {  // both ghosts, t's apex across is infinite: test from u's side
    VertexId d = mesh.vertex(t, f);
    return !in_conflict(mesh, pts, pred, u, point_of(pts, d));
  }
  return !in_conflict(mesh, pts, pred, t, point_of(pts, e));
}

}  // namespace dt3
