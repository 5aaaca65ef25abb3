// mesh_attributes.cpp - vertex_to_simplex, coplanar, convex_hull, vertex_neighbor_vertices and
// transform of the Python Delaunay object, computed from dt3's tets.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include "mesh_queries.hpp"

namespace dt3::python {

std::vector<std::int32_t> vertex_to_simplex(const MeshView& mesh) {
  std::vector<std::int32_t> out(mesh.npoints, -1);
  for (std::size_t t = 0; t < mesh.ntets; ++t)
    for (int i = 0; i < 4; ++i) out[mesh.tets[4 * t + i]] = static_cast<std::int32_t>(t);
  return out;
}

std::vector<std::int32_t> duplicate_rows(const std::vector<std::uint32_t>& vertex_map,
                                         const std::vector<std::int32_t>& vertex_to_simplex) {
  std::vector<std::int32_t> rows;
  for (std::size_t p = 0; p < vertex_map.size(); ++p) {
    std::uint32_t rep = vertex_map[p];
    if (rep == p) continue;
    rows.insert(rows.end(), {static_cast<std::int32_t>(p), vertex_to_simplex[rep],
                             static_cast<std::int32_t>(rep)});
  }
  return rows;
}

std::vector<std::int32_t> hull_triangles(const MeshView& mesh) {
  // For a positive tet (v0,v1,v2,v3) these orders of the facet opposite vertex i are the ones
  // with vertex i on the negative side, i.e. the facet normal points away from the tet.
  static constexpr int kOutward[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::vector<std::int32_t> out;
  for (std::size_t t = 0; t < mesh.ntets; ++t)
    for (int i = 0; i < 4; ++i) {
      if (mesh.neighbors[4 * t + i] >= 0) continue;
      for (int k : kOutward[i]) out.push_back(static_cast<std::int32_t>(mesh.tets[4 * t + k]));
    }
  return out;
}

namespace {

// Rows of a CSR structure from per-row counts: indptr[k] = counts[0] + ... + counts[k-1].
std::vector<std::int32_t> offsets_from_counts(const std::vector<std::int32_t>& counts) {
  std::vector<std::int32_t> indptr(counts.size() + 1, 0);
  for (std::size_t k = 0; k < counts.size(); ++k) indptr[k + 1] = indptr[k] + counts[k];
  return indptr;
}

// Every edge once, as (lower, higher): the higher ends listed per lower end, sorted, unique.
Adjacency upper_edges(const MeshView& mesh) {
  std::vector<std::int32_t> counts(mesh.npoints, 0);
  auto for_each_edge = [&](auto&& f) {
    for (std::size_t t = 0; t < mesh.ntets; ++t) {
      const std::uint32_t* v = mesh.tets + 4 * t;
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) f(std::min(v[i], v[j]), std::max(v[i], v[j]));
    }
  };
  for_each_edge([&](std::uint32_t a, std::uint32_t) { ++counts[a]; });
  Adjacency up{offsets_from_counts(counts), {}};
  up.indices.resize(static_cast<std::size_t>(up.indptr.back()));
  std::vector<std::int32_t> fill(up.indptr.begin(), up.indptr.end() - 1);
  for_each_edge([&](std::uint32_t a, std::uint32_t b) {
    up.indices[fill[a]++] = static_cast<std::int32_t>(b);
  });
  // Compact each row in place after sorting it (an edge is listed once per tet around it).
  std::int32_t write = 0;
  for (std::size_t k = 0; k < mesh.npoints; ++k) {
    auto first = up.indices.begin() + up.indptr[k], last = up.indices.begin() + up.indptr[k + 1];
    std::sort(first, last);
    auto end = std::unique(first, last);
    up.indptr[k] = write;
    write = static_cast<std::int32_t>(std::copy(first, end, up.indices.begin() + write) -
                                      up.indices.begin());
  }
  up.indptr[mesh.npoints] = write;
  up.indices.resize(static_cast<std::size_t>(write));
  return up;
}

}  // namespace

Adjacency vertex_adjacency(const MeshView& mesh) {
  Adjacency up = upper_edges(mesh);
  std::vector<std::int32_t> counts(mesh.npoints, 0);
  for (std::size_t a = 0; a < mesh.npoints; ++a) {
    counts[a] += up.indptr[a + 1] - up.indptr[a];
    for (std::int32_t e = up.indptr[a]; e < up.indptr[a + 1]; ++e) ++counts[up.indices[e]];
  }
  Adjacency adj{offsets_from_counts(counts), {}};
  adj.indices.resize(static_cast<std::size_t>(adj.indptr.back()));
  std::vector<std::int32_t> fill(adj.indptr.begin(), adj.indptr.end() - 1);
  // Lower neighbours first, in ascending a, then the higher ones (ascending already): each row
  // comes out sorted without a second sort.
  for (std::size_t a = 0; a < mesh.npoints; ++a)
    for (std::int32_t e = up.indptr[a]; e < up.indptr[a + 1]; ++e)
      adj.indices[fill[up.indices[e]]++] = static_cast<std::int32_t>(a);
  for (std::size_t a = 0; a < mesh.npoints; ++a)
    for (std::int32_t e = up.indptr[a]; e < up.indptr[a + 1]; ++e)
      adj.indices[fill[a]++] = up.indices[e];
  return adj;
}

namespace {

// inv(T) by LU with partial pivoting, like LAPACK's dgesv that scipy calls, so both round
// alike. Returns false when T is singular or its reciprocal condition number (1-norm, exact
// here where dgecon estimates) is below scipy's limit of 1000 eps.
bool invert3(double t[3][3], double inv[3][3]) {
  double norm = 0;
  for (int j = 0; j < 3; ++j)
    norm = std::max(norm, std::fabs(t[0][j]) + std::fabs(t[1][j]) + std::fabs(t[2][j]));
  int perm[3] = {0, 1, 2};
  for (int k = 0; k < 3; ++k) {
    int p = k;
    for (int i = k + 1; i < 3; ++i)
      if (std::fabs(t[i][k]) > std::fabs(t[p][k])) p = i;
    if (t[p][k] == 0) return false;
    std::swap(t[p], t[k]);
    std::swap(perm[p], perm[k]);
    for (int i = k + 1; i < 3; ++i) {
      t[i][k] /= t[k][k];
      for (int j = k + 1; j < 3; ++j) t[i][j] -= t[i][k] * t[k][j];
    }
  }
  for (int c = 0; c < 3; ++c) {  // column c of inv: solve L U x = P e_c
    double x[3];
    for (int i = 0; i < 3; ++i) {
      x[i] = perm[i] == c ? 1.0 : 0.0;
      for (int j = 0; j < i; ++j) x[i] -= t[i][j] * x[j];
    }
    for (int i = 2; i >= 0; --i) {
      for (int j = i + 1; j < 3; ++j) x[i] -= t[i][j] * x[j];
      x[i] /= t[i][i];
    }
    for (int i = 0; i < 3; ++i) inv[i][c] = x[i];
  }
  double inv_norm = 0;
  for (int j = 0; j < 3; ++j)
    inv_norm = std::max(inv_norm, std::fabs(inv[0][j]) + std::fabs(inv[1][j]) + std::fabs(inv[2][j]));
  const double rcond = 1.0 / (norm * inv_norm);
  return std::isfinite(rcond) && rcond >= 1000 * std::numeric_limits<double>::epsilon();
}

}  // namespace

std::vector<double> barycentric_transforms(const MeshView& mesh) {
  std::vector<double> out(12 * mesh.ntets);
  const auto n = static_cast<std::ptrdiff_t>(mesh.ntets);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t t = 0; t < n; ++t) {
    const std::uint32_t* v = mesh.tets + 4 * t;
    const double* origin = mesh.xyz + 3 * std::size_t(v[3]);
    // scipy hands its row-major T to Fortran, so LAPACK factors T^T; so does this.
    double a[3][3], inv[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a[i][j] = mesh.xyz[3 * std::size_t(v[i]) + j] - origin[j];
    double* row = out.data() + 12 * t;
    if (!invert3(a, inv)) {
      std::fill(row, row + 12, std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    for (int i = 0; i < 3; ++i)  // inv(T) = inv(T^T)^T
      for (int j = 0; j < 3; ++j) row[3 * i + j] = inv[j][i];
    std::memcpy(row + 9, origin, 3 * sizeof(double));
  }
  return out;
}

}  // namespace dt3::python
