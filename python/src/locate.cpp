// locate.cpp - find_simplex: exact point location in a dt3 triangulation.
//
// A visibility walk: from a tet, cross any facet that has the query strictly on its far side
// (exact orient3d), until no facet does (the query is in the closed tet) or the facet crossed
// is on the hull (the query is strictly beyond a hull plane, so outside the convex hull). Both
// answers are exact whatever path the walk takes. The facet tested first rotates
// pseudo-randomly (the "remembering stochastic walk"), which ends on any triangulation with
// probability 1; a cap on the steps falls back to testing every tet, so the answer is exact
// and the time bounded even so.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dt3/error.hpp"
#include "mesh_queries.hpp"
#include "predicates/predicates.hpp"

namespace dt3::python {

namespace {

constexpr std::int32_t kOutside = -1;
constexpr std::int32_t kUndecided = -2;

// For a query with a coordinate the predicates cannot take: kOutside when the query is NaN or
// beyond every supported point (Inf, |x| > 2^140), kUndecided when all coordinates are fine.
std::int32_t screen_query(const double* q, std::size_t index) {
  for (int k = 0; k < 3; ++k)
    if (std::isnan(q[k]) || std::fabs(q[k]) > kMaxMagnitude) return kOutside;
  for (int k = 0; k < 3; ++k)
    if (q[k] != 0 && std::fabs(q[k]) < kMinMagnitude) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "query point %zu: coordinate %c = %.17g is below the supported range "
                    "(0 or |x| >= 2^-140): its location cannot be decided exactly",
                    index, "xyz"[k], q[k]);
      throw Error(ErrorCode::kInvalidInput, buf);
    }
  return kUndecided;
}

// orient3d of tet t with vertex i replaced by the query: negative iff q is strictly beyond the
// facet opposite vertex i.
Sign facet_side(const MeshView& mesh, std::size_t t, int i, const double* q) {
  const double* p[4];
  for (int k = 0; k < 4; ++k) p[k] = k == i ? q : mesh.xyz + 3 * std::size_t(mesh.tets[4 * t + k]);
  return orient3d(p[0], p[1], p[2], p[3]);
}

bool contains(const MeshView& mesh, std::size_t t, const double* q) {
  for (int i = 0; i < 4; ++i)
    if (facet_side(mesh, t, i, q) == Sign::kNegative) return false;
  return true;
}

std::int32_t scan(const MeshView& mesh, const double* q) {
  for (std::size_t t = 0; t < mesh.ntets; ++t)
    if (contains(mesh, t, q)) return static_cast<std::int32_t>(t);
  return kOutside;
}

std::int32_t walk(const MeshView& mesh, const double* q, std::int32_t start, std::uint32_t& rng) {
  std::int32_t t = start;
  const std::size_t cap = mesh.ntets + 64;
  for (std::size_t step = 0; step < cap; ++step) {
    rng ^= rng << 13, rng ^= rng >> 17, rng ^= rng << 5;  // xorshift32
    const int first = static_cast<int>(rng & 3);
    int crossed = -1;
    for (int j = 0; j < 4 && crossed < 0; ++j) {
      const int i = (first + j) & 3;
      if (facet_side(mesh, std::size_t(t), i, q) == Sign::kNegative) crossed = i;
    }
    if (crossed < 0) return t;
    const std::int32_t next = mesh.neighbors[4 * std::size_t(t) + crossed];
    if (next < 0) return kOutside;
    t = next;
  }
  return scan(mesh, q);
}

}  // namespace

std::vector<std::int32_t> find_simplices(const MeshView& mesh, const double* queries,
                                         std::size_t count, bool brute_force) {
  std::vector<std::int32_t> out(count);
  for (std::size_t k = 0; k < count; ++k) out[k] = screen_query(queries + 3 * k, k);
  if (mesh.ntets == 0) return std::vector<std::int32_t>(count, kOutside);
  // Fixed chunks, each walking from tet 0 with its own seed and then from its previous answer
  // (nearby queries walk short paths): the tet reported for a query on a shared facet depends
  // on the chunk alone, never on the thread count or the schedule.
  constexpr std::size_t kChunk = 256;
  const auto chunks = static_cast<std::ptrdiff_t>((count + kChunk - 1) / kChunk);
#pragma omp parallel for schedule(dynamic, 1)
  for (std::ptrdiff_t c = 0; c < chunks; ++c) {
    std::int32_t start = 0;
    std::uint32_t rng = (static_cast<std::uint32_t>(c) + 1) * 0x9e3779b9u | 1u;  // never 0
    const std::size_t end = std::min(count, (std::size_t(c) + 1) * kChunk);
    for (std::size_t k = std::size_t(c) * kChunk; k < end; ++k) {
      if (out[k] != kUndecided) continue;
      const double* q = queries + 3 * k;
      out[k] = brute_force ? scan(mesh, q) : walk(mesh, q, start, rng);
      if (out[k] >= 0) start = out[k];
    }
  }
  return out;
}

}  // namespace dt3::python
