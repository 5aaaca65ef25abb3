// dt3/verify.hpp - an independent exact check that a tet mesh is the Delaunay triangulation
// of a point set. It shares nothing with the triangulator but the exact predicates and the
// file readers.
//
// Checks (all exact): every vertex index in range; every tet positively oriented; every
// interior facet shared by exactly two tets with opposite orientations, none by more; the hull
// facets form a closed 2-manifold that is convex at every edge; every distinct input point is
// a vertex (exact duplicates may map to one); Euler characteristic V - E + F - T = 1 (a ball);
// every interior facet locally Delaunay under exact, unperturbed insphere (co-spherical facets,
// insphere == 0, are counted, not failed). Locally Delaunay everywhere plus a valid
// triangulation of the convex hull means Delaunay.
//
// Those checks alone do not prove the tets cover the hull exactly once (two tets sharing only a
// vertex pass all of them, Euler characteristic included), so the verifier adds one more: it
// takes a probe point strictly inside one tet (symbolic, infinitesimally close to one of its
// vertices, so it exists even where no double lies strictly inside: src/verify/cover_checks.cpp)
// and checks that no other tet's closure holds it and that it lies strictly on the inner side
// of every hull facet's plane. src/verify/verify.cpp
// gives the argument that all checks together imply a Delaunay triangulation of the hull.
//
// Throws dt3::Error: kInvalidInput when a coordinate is outside the exact predicates' supported
// range (dt3::coordinate_in_range), kResources when 4m does not fit 32 bits (m >= 2^30).
// Meshes under 32768 tets are checked on one thread whatever `threads` says.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dt3 {

struct VerifyOptions {
  int threads = 0;               // 0: all cores
  std::size_t max_reported = 5;  // offending tets named in `problems`
};

struct VerifyReport {
  bool ok = false;
  std::size_t points = 0;              // input points
  std::size_t distinct_points = 0;     // after merging exact duplicates
  std::size_t tets = 0;
  std::size_t vertices_used = 0;       // distinct vertex ids referenced by tets
  std::size_t missing_points = 0;      // distinct input points that are no vertex
  std::size_t bad_index = 0;           // vertex ids out of range
  std::size_t degenerate_tets = 0;     // tets with a repeated vertex
  std::size_t non_positive_tets = 0;   // orient3d <= 0
  std::size_t interior_facets = 0;
  std::size_t hull_facets = 0;
  std::size_t overshared_facets = 0;   // facets in more than two tets
  std::size_t same_orientation_facets = 0;  // facet shared twice with the same orientation
  std::size_t hull_nonmanifold_edges = 0;   // hull edges not in exactly two hull facets
  std::size_t hull_misoriented_edges = 0;   // hull edge whose two hull facets run it the same way
  std::size_t hull_reflex_edges = 0;        // hull edges that are reflex, or flat with the two
                                            // facets folded onto the same side (failures)
  std::size_t hull_coplanar_edges = 0;      // hull edges whose two facets are coplanar and lie on
                                            // either side of the edge (allowed, counted)
  std::size_t duplicate_vertices = 0;       // vertex ids whose point exactly equals another
                                            // vertex's (one location used under two ids)
  bool probe_found = false;                 // some tet is positive, so the probe exists
  std::size_t tets_covering_probe = 0;      // tets whose closure holds the probe (must be 1)
  std::size_t hull_facets_not_facing_probe = 0;  // hull facets without the probe strictly on
                                                 // their inner side (must be 0)
  std::size_t edges = 0;                    // distinct edges (E of the Euler characteristic)
  std::int64_t euler_characteristic = 0;    // V - E + F - T over the tets with valid ids
  std::size_t non_delaunay_facets = 0;      // insphere > 0 across an interior facet
  std::size_t cospherical_facets = 0;       // insphere == 0 (reported, not failed)
  double seconds = 0;
  std::vector<std::string> problems;   // the first few failures, each naming a tet
  std::string summary() const;         // one line
  std::string json() const;            // every count
};

// xyz: 3n doubles; tets: 4m vertex ids (0-based) into xyz.
VerifyReport verify_delaunay(const double* xyz, std::size_t n, const std::uint32_t* tets,
                             std::size_t m, const VerifyOptions& options = {});

}  // namespace dt3
