// dt3/triangulate.hpp - the exact 3D Delaunay triangulation of a point set, in parallel.
//
// By default (Kernel::kCavity) dt3 inserts the points in batches along a space-filling curve,
// each thread putting the points of its own range of the curve into their Bowyer-Watson
// cavities. The paper's kernel (Kernel::kFlip) inserts in rounds (every tetrahedron holding
// uninserted points splits 1-to-4 at the one nearest its circumcenter), flips locally
// non-Delaunay facets after each round (2-3 and 3-2, collisions settled by a min-id vote), and
// repairs the facets flipping cannot fix by star splaying. Predicates are exact with symbolic
// perturbation (lexicographic order), so the result is the unique perturbed Delaunay
// triangulation: the same set of tets for either kernel, every thread count and every run, and
// the same as CGAL's Delaunay_triangulation_3.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace dt3 {

enum class InsertionRule {
  kCircumcenter,  // each tet inserts the point nearest its circumcenter (the paper's rule)
  kFirst,         // each tet inserts its first point in curve order (for experiments)
};

// Both give the same tets (the perturbed Delaunay triangulation is unique).
enum class Kernel {
  kCavity,  // the default: each batch by Bowyer-Watson insertion in parallel ranges of the
            // curve order (fastest; nothing to flip or repair)
  kFlip,    // the paper's: rounds of 1-4 splits, parallel flips, star-splaying repair
};

struct Options {
  int threads = 0;                        // 0: all cores (omp_get_max_threads()); 1..1024
  Kernel kernel = Kernel::kCavity;
  InsertionRule rule = InsertionRule::kCircumcenter;  // the flip kernel's pick per tet
  bool record_rounds = true;              // keep per-round counts in Stats::rounds
  bool check = false;                     // run the mesh invariant check after every phase
  // Called once, on the calling thread, as soon as the library has stopped reading xyz: at
  // the end of set-up, which leaves a sorted copy to work on (not called if set-up throws). A
  // caller that can fetch its points again may free them here (their 24 bytes per point then
  // need not stay beside the mesh); the CLI does, and reads its file again if it has to write
  // the points (1M points: peak 284 -> 263 MB).
  std::function<void()> input_done;
};

struct RoundStats {
  std::size_t inserted = 0;   // points inserted in the round
  std::size_t flips23 = 0, flips32 = 0;
  std::size_t flips44 = 0;    // degenerate 4-4 flips (four coplanar points, edge of degree 4)
  std::size_t flip_passes = 0;
};

struct Stats {
  std::size_t points = 0, duplicates = 0, tets = 0;
  int threads = 1;
  double seconds_setup = 0;    // validation, sort, deduplication, first tetrahedron
  double seconds_insert = 0;   // insertion rounds: votes, splits, redistribution
  double seconds_flip = 0;     // flipping after each round (relocation of points included)
  double seconds_repair = 0;   // star splaying
  double seconds_degenerate = 0;  // cavity insertion of points that never lay strictly inside
  double seconds_output = 0;   // compaction into the output arrays
  double seconds_total = 0;    // the whole library call
  std::size_t rounds = 0;
  std::vector<RoundStats> per_round;
  std::size_t flips23 = 0, flips32 = 0, flips44 = 0;
  std::size_t nondelaunay_facets_after_flip = 0;  // locally non-Delaunay facets left to repair
  std::size_t nondelaunay_points_after_flip = 0;  // distinct vertices of those facets
  std::size_t stars_rebuilt = 0;
  std::size_t degenerate_inserted = 0;            // points inserted by the cavity fallback
  std::size_t first_batch = 0;  // points of the first batch, inserted one by one into their cavity
  std::size_t cavity_slab = 0;    // cavity kernel: points whose cavity crossed a range border
  std::size_t cavity_slab_again = 0;  // ... and then a slab border, tried in slabs across it
  std::size_t cavity_serial = 0;  // ... and left by the slabs (one run: its slots): one by one
  std::size_t cavity_sorted = 0;  // cavity kernel: cavities with over 126 boundary vertices
  std::size_t located_by_walk = 0;  // pending points relocated by a walk after a flip
  std::size_t located_by_scan = 0;  // ... and by a scan of all tets (the walk failed)
  std::size_t orient_static = 0, orient_semistatic = 0, orient_exact = 0;
  std::size_t insphere_static = 0, insphere_semistatic = 0, insphere_exact = 0,
              insphere_perturbed = 0;
  std::size_t peak_rss_bytes = 0;
  std::string json() const;  // every field, one JSON object
};

struct Triangulation {
  std::vector<std::uint32_t> tets;       // 4 per tet: input point indices, positively oriented
  std::vector<std::int32_t> neighbors;   // 4 per tet: neighbour i opposite vertex i, -1 on the hull
  std::vector<std::uint32_t> vertex_map; // per input point: the input index kept for it
  std::size_t duplicates = 0;            // input points merged into an earlier equal point
  Stats stats;
  std::size_t size() const { return tets.size() / 4; }
};

// xyz: 3n doubles (x0 y0 z0 x1 ...), read in place, not copied by the caller. Throws dt3::Error:
// kUsage (bad options), kInvalidInput (NaN/Inf or a coordinate outside the predicates' range,
// naming the point), kDegenerate (fewer than 4 distinct points, or all of them on one plane or
// line), kResources (beyond the index types).
Triangulation triangulate(const double* xyz, std::size_t n, const Options& options = {});

// Peak resident set size of this process so far (VmHWM), in bytes; 0 if unknown.
std::size_t peak_rss_bytes();

}  // namespace dt3
