// setup.cpp - set-up phase: validate, sort along a space-filling curve, merge duplicates,
// build the first tetrahedron with its four ghosts, assign the batches, locate the first one.
//
// Invariants established: pts holds distinct points in curve order (order/hilbert.hpp);
// vertex ids index pts; the mesh is one positive tet plus four ghosts; every vertex has its
// level and pending holds the first batch's (batches.hpp), each with loc = the tet that holds
// it (inside the tet, or strictly beyond a ghost's hull facet) and nonstrict = 1 when it lies
// on the tet's boundary (a 1-4 split there would make a flat tet); the other vertices have
// loc 0 (not inserted).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "dt3/error.hpp"
#include "order/hilbert.hpp"
#include "order/radix_sort.hpp"
#include "parallel/memory.hpp"
#include "phases/batches.hpp"
#include "phases/conflict.hpp"
#include "phases/state.hpp"

namespace dt3 {

// Checks every coordinate (first_unsupported_coordinate()) and takes the bounding box, in one
// pass over chunks of points on every thread (1M uniform points, 2 threads: 2.9 ms; the two
// scans on one thread took 3.0 + 1.5 ms).
Box checked_bounding_box(const Runtime& rt, const double* xyz, std::size_t n) {
  const std::size_t chunks = std::max<std::size_t>(1, std::min<std::size_t>(64, n / 16384));
  auto lo_of = [&](std::size_t c) { return n * c / chunks; };
  std::vector<std::size_t> bad(chunks, SIZE_MAX);
  std::vector<Box> box(chunks);
  parallel_blocks(rt, chunks, [&](std::size_t c) {
    const std::size_t a = lo_of(c), e = lo_of(c + 1);
    if (a == e) return;
    if (const std::size_t i = first_unsupported_coordinate(xyz + 3 * a, e - a); i != SIZE_MAX) {
      bad[c] = 3 * a + i;
      return;
    }
    Box& b = box[c];
    for (int k = 0; k < 3; ++k) b.lo[k] = b.hi[k] = xyz[3 * a + k];
    for (std::size_t i = a; i < e; ++i)
      for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], xyz[3 * i + k]), b.hi[k] = std::max(b.hi[k], xyz[3 * i + k]);
  });
  for (std::size_t c = 0; c < chunks; ++c) {
    if (bad[c] == SIZE_MAX) continue;
    char buf[256];
    const double x = xyz[bad[c]];
    const char* why = std::isnan(x)   ? "is NaN"
                      : std::isinf(x) ? "is infinite"
                                      : "is outside the supported range (0 or 2^-140 <= |x| <= 2^140)";
    std::snprintf(buf, sizeof buf, "point %zu: coordinate %c = %.17g %s", bad[c] / 3, "xyz"[bad[c] % 3], x, why);
    throw Error(ErrorCode::kInvalidInput, buf);
  }
  if (n < 4)
    throw Error(ErrorCode::kDegenerate,
                "input has " + std::to_string(n) + " points: at least 4 are needed for tetrahedra");
  Box all = box[0];
  for (std::size_t c = 1; c < chunks; ++c)
    for (int k = 0; k < 3; ++k) all.lo[k] = std::min(all.lo[k], box[c].lo[k]), all.hi[k] = std::max(all.hi[k], box[c].hi[k]);
  return all;
}

namespace {

// Sorts along the Hilbert curve (order/hilbert.hpp), merges exact duplicates (the lowest
// input index is kept).
void sort_and_merge(DelaunayState& s, const double* xyz, std::size_t n, const Box& box, Triangulation& tri) {
  const double *lo = box.lo, *hi = box.hi;
  s.pred = Predicates(lo, hi);
  double scale[3];
  for (int k = 0; k < 3; ++k) scale[k] = hi[k] > lo[k] ? 2097151.0 / (hi[k] - lo[k]) : 0.0;
  KeyedList keyed;
  reserve_scratch(keyed, n);  // (whole huge pages: a 4 KiB tail page cost 9.4 us to fault here)
  keyed.resize(n);
  parallel_for(s.rt, n, [&](std::size_t i) {
    std::uint32_t c[3];
    for (int k = 0; k < 3; ++k) {
      const double q = (xyz[3 * i + k] - lo[k]) * scale[k];
      c[k] = static_cast<std::uint32_t>(std::min(std::max(q, 0.0), 2097151.0));
    }
    keyed[i] = {curve_key(c[0], c[1], c[2]), static_cast<std::uint32_t>(i)};
  });
  radix_sort(s.rt, keyed, 63);
  // Equal points have equal keys: order each run of equal keys by coordinates (stable, so the
  // lowest input index of equal points comes first and becomes the representative).
  auto by_point = [&](const KeyedIndex& a, const KeyedIndex& b) {
    return lex_less(xyz + 3 * std::size_t{a.index}, xyz + 3 * std::size_t{b.index});
  };
  for (std::size_t i = 0, j; i < n; i = j) {
    for (j = i + 1; j < n && keyed[j].key == keyed[i].key;) ++j;
    if (j - i > 1) std::stable_sort(keyed.begin() + i, keyed.begin() + j, by_point);
  }
  s.orig.reset(n, n);
  s.merged.clear();
  s.inputs = n;
  for (std::size_t i = 0; i < n; ++i) {
    const double* p = xyz + 3 * std::size_t{keyed[i].index};
    bool same = !s.orig.empty() && keyed[i].key == keyed[i - 1].key &&
                !lex_less(xyz + 3 * std::size_t{s.orig.back()}, p);
    if (!same) s.orig.push_back(keyed[i].index);
    else s.merged.emplace_back(keyed[i].index, s.orig.back());
  }
  std::sort(s.merged.begin(), s.merged.end());
  tri.duplicates = n - s.orig.size();
  reserve_populated(s.pts, 3 * s.orig.size());
  s.pts.resize(3 * s.orig.size());  // (uninitialized: filled right below)
  // The input is read in curve order, all over it: each point is fetched 32 ahead, both
  // lines a point may straddle (1M uniform points, 2 threads: 12 -> 7.5 ms; its first line
  // only, 8.9 ms 16 ahead and 11.7 ms 32 ahead; both lines 64 ahead, 7.4).
  const std::size_t nv = s.orig.size();
  parallel_for(s.rt, nv, [&](std::size_t v) {
    if (v + 32 < nv) {
      const double* p = xyz + 3 * std::size_t{s.orig[v + 32]};
      __builtin_prefetch(p), __builtin_prefetch(p + 2);
    }
    for (int k = 0; k < 3; ++k) s.pts[3 * v + k] = xyz[3 * std::size_t{s.orig[v]} + k];
  });
}

// Exactly collinear: every coordinate-plane projection has zero area (orient2d, written as an
// orient3d with the third coordinate zeroed and an apex at (0,0,1)).
bool collinear(const double* a, const double* b, const double* c) {
  static constexpr double up[3] = {0, 0, 1};
  for (int k = 0; k < 3; ++k) {
    int i = (k + 1) % 3, j = (k + 2) % 3;
    double pa[3] = {a[i], a[j], 0}, pb[3] = {b[i], b[j], 0}, pc[3] = {c[i], c[j], 0};
    if (orient3d(pa, pb, pc, up) != Sign::kZero) return false;
  }
  return true;
}

double dist2(const double* a, const double* b) {
  double d = 0;
  for (int k = 0; k < 3; ++k) d += (a[k] - b[k]) * (a[k] - b[k]);
  return d;
}

enum class Span { kSolid, kLine, kPlane };

// Four vertices in general position, spread out (floating-point guesses, exact checks), among
// every stride-th vertex; kLine or kPlane when those span no more.
Span pick_tetrahedron(const DelaunayState& s, VertexId stride, VertexId out[4]) {
  const VertexId nv = static_cast<VertexId>(s.vertices());
  VertexId a = 0, b = stride, c = kGhostVertex, d = kGhostVertex;
  for (VertexId v = 0; v < nv; v += stride)
    if (s.point(v)[0] < s.point(a)[0]) a = v;
  b = a == 0 ? stride : 0;
  for (VertexId v = 0; v < nv; v += stride)
    if (v != a && dist2(s.point(v), s.point(a)) > dist2(s.point(b), s.point(a))) b = v;
  double best = -1;
  for (VertexId v = 0; v < nv; v += stride) {
    if (v == a || v == b || collinear(s.point(a), s.point(b), s.point(v))) continue;
    const double *p = s.point(a), *q = s.point(b), *r = s.point(v);
    double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]}, w[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2], cz = u[0] * w[1] - u[1] * w[0];
    double area = cx * cx + cy * cy + cz * cz;
    if (area > best) best = area, c = v;
  }
  if (c == kGhostVertex) return Span::kLine;
  best = -1;
  for (VertexId v = 0; v < nv; v += stride) {
    if (v == a || v == b || v == c) continue;
    Sign o = s.pred.orient3d(s.point(a), s.point(b), s.point(c), s.point(v));
    if (o == Sign::kZero) continue;
    const double *p = s.point(a), *q = s.point(b), *r = s.point(c), *t = s.point(v);
    double m[3][3];
    for (int k = 0; k < 3; ++k) m[0][k] = q[k] - p[k], m[1][k] = r[k] - p[k], m[2][k] = t[k] - p[k];
    double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                 m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                 m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if (std::fabs(det) > best) best = std::fabs(det), d = v;
  }
  if (d == kGhostVertex) return Span::kPlane;
  if (s.pred.orient3d(s.point(a), s.point(b), s.point(c), s.point(d)) == Sign::kNegative) std::swap(c, d);
  out[0] = a, out[1] = b, out[2] = c, out[3] = d;
  return Span::kSolid;
}

// The first tetrahedron, picked among a sample of about 8192 vertices (spread over the whole
// input: they are in curve order), or among all of them when the sample is flat. Four scans
// of every point took 0.03 s at 1M points, one thread; its shape hardly matters.
void first_tetrahedron(const DelaunayState& s, VertexId out[4]) {
  const std::size_t nv = s.vertices();
  if (nv < 4)
    throw Error(ErrorCode::kDegenerate,
                "input has only " + std::to_string(nv) + " distinct points: at least 4 are needed");
  const VertexId stride = static_cast<VertexId>(std::max<std::size_t>(1, nv / 8192));
  if (stride > 1 && pick_tetrahedron(s, stride, out) == Span::kSolid) return;
  switch (pick_tetrahedron(s, 1, out)) {
    case Span::kSolid: return;
    case Span::kLine: throw Error(ErrorCode::kDegenerate, "input spans only a line: no tetrahedra");
    case Span::kPlane: throw Error(ErrorCode::kDegenerate, "input spans only a plane: no tetrahedra");
  }
}

// Tet 0 = the first tetrahedron; tets 1..4 = the ghosts on its facets.
void build_first_mesh(DelaunayState& s, const VertexId v[4]) {
  // A Delaunay tetrahedralization of random points has about 6.8 tets per point (fewer for
  // most structured inputs); reserving that once spares the copies and faults of regrowth.
  const std::size_t expected = s.vertices() * 7 + 4096;
  s.mesh.reserve(expected);
  if (s.flip_scratch) {
    reserve_huge(s.vote, expected);
    reserve_huge(s.owner, expected);
    reserve_huge(s.flip_epoch, expected);
  }
  s.mesh.resize(5);
  s.mesh.set_tet(0, v[0], v[1], v[2], v[3]);
  TetId all[5] = {0, 1, 2, 3, 4};
  for (int i = 0; i < 4; ++i) {
    const int* f = kFacetVertex[i];
    // The ghost lists the facet as the real tet sees it from outside, the infinite vertex last.
    s.mesh.set_tet(1 + i, v[f[0]], v[f[1]], v[f[2]], kGhostVertex);
  }
  link_matching(s.mesh, all, 5);
}

// Only the first batch is located here: a later batch's points get their start tets when
// it begins (batches.cpp), so locating them all here was 3M orientation tests at 1M points
// for nothing.
void locate_first_batch(DelaunayState& s, const VertexId first[4]) {
  const std::size_t nv = s.vertices();
  reserve_scratch(s.loc, nv);  // (freed before the last batch)
  s.loc.assign(nv, 0);
  if (s.flip_scratch) s.nonstrict.assign(nv, 0);  // (the cavity kernel never splits 1-4)
  for (int i = 0; i < 4; ++i) s.loc[first[i]] = kInserted;
  assign_levels(s);
  parallel_for(s.rt, s.pending.size(), [&](std::size_t i) {
    const VertexId v = s.pending[i];
    const double* q = s.point(v);
    bool boundary = false;
    for (int f = 0; f < 4; ++f) {
      Sign o = orient_replaced(s.mesh, s.pts.data(), s.pred, 0, f, q);
      if (o == Sign::kNegative) {
        s.loc[v] = 1 + f;  // strictly beyond facet f: its ghost holds it
        return;
      }
      boundary |= o == Sign::kZero;
    }
    if (s.flip_scratch) s.nonstrict[v] = boundary;
  });
}

}  // namespace

void link_matching(TetMesh& mesh, const TetId* tets, std::size_t k) {
  auto sorted_facet = [&](TetId t, int f, VertexId out[3]) {
    for (int j = 0; j < 3; ++j) out[j] = mesh.vertex(t, kFacetVertex[f][j]);
    std::sort(out, out + 3);
  };
  for (std::size_t i = 0; i < k; ++i)
    for (int f = 0; f < 4; ++f) {
      VertexId x[3];
      sorted_facet(tets[i], f, x);
      for (std::size_t j = i + 1; j < k; ++j)
        for (int g = 0; g < 4; ++g) {
          VertexId y[3];
          sorted_facet(tets[j], g, y);
          if (std::equal(x, x + 3, y)) mesh.link(tets[i], f, tets[j], g);
        }
    }
}

void setup_phase(DelaunayState& s, const double* xyz, std::size_t n, Triangulation& tri) {
  const Box box = checked_bounding_box(s.rt, xyz, n);
  if (n > kMaxVertices)
    throw Error(ErrorCode::kResources, "more than " + std::to_string(kMaxVertices) + " points");
  sort_and_merge(s, xyz, n, box, tri);
  VertexId first[4];
  first_tetrahedron(s, first);
  build_first_mesh(s, first);
  locate_first_batch(s, first);
}

}  // namespace dt3
