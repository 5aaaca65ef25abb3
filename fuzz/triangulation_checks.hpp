// triangulation_checks.hpp - the triangulator fuzz target's own checks of what the verifier
// does not look at (neighbours, the duplicate map, counts), and its prediction of kDegenerate.
// Quadratic loops are fine: a fuzz case has at most a few hundred points.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dt3/triangulate.hpp"
#include "fuzz_support.hpp"
#include "predicates/predicates.hpp"

namespace dt3::fuzz {

inline const double* point(const std::vector<double>& xyz, std::size_t i) { return &xyz[3 * i]; }

inline bool same_point(const std::vector<double>& xyz, std::size_t i, std::size_t j) {
  return xyz[3 * i] == xyz[3 * j] && xyz[3 * i + 1] == xyz[3 * j + 1] &&
         xyz[3 * i + 2] == xyz[3 * j + 2];
}

// a, b, c (a != b) are collinear iff orient3d(a, b, c, q) == 0 for q = a moved along each axis:
// a plane through non-collinear a, b, c has a normal with some nonzero component k, and moving
// a along axis k alone leaves that plane. The moved coordinate is 0 or 1, so q stays in range.
inline bool collinear(const double* a, const double* b, const double* c) {
  for (int k = 0; k < 3; ++k) {
    double q[3] = {a[0], a[1], a[2]};
    q[k] = a[k] == 0 ? 1 : 0;
    if (orient3d(a, b, c, q) != Sign::kZero) return false;
  }
  return true;
}

// True iff some four points form a tet of nonzero volume (exactly). Every point before b equals
// the first and every point before c lies on line ab, so the first d off plane abc decides.
inline bool spans_a_tet(const std::vector<double>& xyz) {
  const std::size_t n = xyz.size() / 3;
  if (n < 4) return false;
  std::size_t b = 1;
  while (b < n && same_point(xyz, 0, b)) ++b;
  std::size_t c = b + 1;
  while (c < n && collinear(point(xyz, 0), point(xyz, b), point(xyz, c))) ++c;
  for (std::size_t d = c + 1; d < n; ++d) {
    if (orient3d(point(xyz, 0), point(xyz, b), point(xyz, c), point(xyz, d)) != Sign::kZero) {
      return true;
    }
  }
  return false;
}

// Each tet's ids sorted, then the tets sorted: equal iff the same vertex sets (orientation is
// the verifier's business).
inline std::vector<std::uint32_t> sorted_tets(const std::vector<std::uint32_t>& tets) {
  std::vector<std::array<std::uint32_t, 4>> list(tets.size() / 4);
  for (std::size_t t = 0; t < list.size(); ++t) {
    std::copy_n(tets.begin() + static_cast<std::ptrdiff_t>(4 * t), 4, list[t].begin());
    std::sort(list[t].begin(), list[t].end());
  }
  std::sort(list.begin(), list.end());
  std::vector<std::uint32_t> out;
  out.reserve(tets.size());
  for (const auto& v : list) out.insert(out.end(), v.begin(), v.end());
  return out;
}

// vertex_map[i] is the lowest index of a point equal to i; duplicates counts the others; only
// kept points are tet vertices.
inline void expect_vertex_map(const std::vector<double>& xyz, const Triangulation& tri) {
  const std::size_t n = xyz.size() / 3;
  if (tri.vertex_map.size() != n) fail("vertex_map has the wrong size");
  std::size_t merged = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t first = 0;
    while (!same_point(xyz, first, i)) ++first;
    if (tri.vertex_map[i] != first) {
      fail("vertex_map[" + std::to_string(i) + "] = " + std::to_string(tri.vertex_map[i]) +
           ", the first equal point is " + std::to_string(first));
    }
    merged += first != i;
  }
  if (tri.duplicates != merged || tri.stats.duplicates != merged) fail("duplicate count wrong");
  for (std::uint32_t v : tri.tets) {
    if (v >= n || tri.vertex_map[v] != v) fail("a merged duplicate is a tet vertex");
  }
}

inline std::array<std::uint32_t, 3> facet(const Triangulation& tri, std::size_t t, int i) {
  std::array<std::uint32_t, 3> f{};
  for (int k = 0, j = 0; k < 4; ++k) {
    if (k != i) f[j++] = tri.tets[4 * t + k];
  }
  std::sort(f.begin(), f.end());
  return f;
}

// Neighbour i of t is -1 (hull) or a tet that lists t back across the same three vertices.
inline void expect_neighbors(const Triangulation& tri, std::size_t hull_facets) {
  const std::size_t m = tri.size();
  std::size_t hull = 0;
  for (std::size_t t = 0; t < m; ++t) {
    for (int i = 0; i < 4; ++i) {
      const std::int32_t nb = tri.neighbors[4 * t + i];
      if (nb == -1) {
        ++hull;
        continue;
      }
      if (nb < 0 || static_cast<std::size_t>(nb) >= m) fail("neighbour out of range");
      const auto u = static_cast<std::size_t>(nb);
      bool back = false;
      for (int j = 0; j < 4 && !back; ++j) {
        back = tri.neighbors[4 * u + j] == static_cast<std::int32_t>(t) &&
               facet(tri, u, j) == facet(tri, t, i);
      }
      if (!back) {
        fail("tet " + std::to_string(t) + " neighbour " + std::to_string(i) + " = " +
             std::to_string(nb) + " does not share that facet back");
      }
    }
  }
  if (hull != hull_facets) {
    fail(std::to_string(hull) + " hull neighbours (-1), the verifier counts " +
         std::to_string(hull_facets) + " hull facets");
  }
}

inline void expect_consistent(const std::vector<double>& xyz, const Triangulation& tri,
                              std::size_t hull_facets) {
  const std::size_t m = tri.size();
  if (tri.tets.size() != 4 * m || tri.neighbors.size() != 4 * m) fail("array sizes disagree");
  if (tri.stats.tets != m || tri.stats.points != xyz.size() / 3) fail("stats counts wrong");
  expect_vertex_map(xyz, tri);
  expect_neighbors(tri, hull_facets);
}

}  // namespace dt3::fuzz
