// mesh_queries.hpp - what the Python Delaunay object derives from a dt3 triangulation: the
// scipy.spatial.Delaunay attributes beyond the tets themselves, and point location.
//
// Plain C++ on raw arrays (no Python types), so the binding can run all of it with the GIL
// released. Indices are int32 because scipy's arrays are intc; the binding refuses inputs whose
// indices would not fit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace dt3::python {

// A triangulation as the binding holds it: every input point (xyz, 3 per point) and the tets as
// dt3 returns them (4 input indices per tet, positively oriented; neighbour i opposite vertex i,
// -1 on the hull).
struct MeshView {
  const double* xyz = nullptr;
  std::size_t npoints = 0;
  const std::uint32_t* tets = nullptr;
  const std::int32_t* neighbors = nullptr;
  std::size_t ntets = 0;
};

// Per input point: one tet that has it as a vertex, -1 for points that are not vertices
// (duplicates merged into an earlier equal point).
std::vector<std::int32_t> vertex_to_simplex(const MeshView& mesh);

// scipy's `coplanar` rows for dt3's left-out points, the duplicates: (point, a tet holding its
// representative, the representative vertex), 3 per row, in input order.
std::vector<std::int32_t> duplicate_rows(const std::vector<std::uint32_t>& vertex_map,
                                         const std::vector<std::int32_t>& vertex_to_simplex);

// Hull triangles, 3 vertices per triangle, ordered so the normal (b-a) x (c-a) points out of
// the hull. One per tet facet with no neighbour, in tet order.
std::vector<std::int32_t> hull_triangles(const MeshView& mesh);

// Compressed rows of the vertex adjacency (the edges of the tets): the neighbours of point k
// are indices[indptr[k] .. indptr[k+1]), ascending; empty for points that are not vertices.
struct Adjacency {
  std::vector<std::int32_t> indptr;  // npoints + 1
  std::vector<std::int32_t> indices;
};
Adjacency vertex_adjacency(const MeshView& mesh);

// scipy's `transform`, 12 doubles per tet: rows 0..2 are inv(T) with T[:, j] = p_j - p_3, row
// 3 is p_3, so the barycentric coordinates of x are c = inv(T) (x - p_3) and 1 - sum(c). As in
// scipy, a tet whose T is numerically singular (reciprocal 1-norm condition number below
// 1000 eps) gets NaN everywhere.
std::vector<double> barycentric_transforms(const MeshView& mesh);

// The index of a tet that contains each query point (closed tets: a point on a shared facet
// gets one of the tets), -1 outside the hull. Exact: every decision is an exact orient3d
// sign. Queries: 3 doubles each; a query with a NaN coordinate gets -1, as does one with an
// infinite coordinate or one beyond the predicates' range (it lies outside the bounding box of
// every supported mesh). Throws dt3::Error(kInvalidInput) for a nonzero coordinate below the
// range (2^-140), where orient3d is not exact. brute_force: test every tet instead of walking.
std::vector<std::int32_t> find_simplices(const MeshView& mesh, const double* queries,
                                         std::size_t count, bool brute_force);

}  // namespace dt3::python
