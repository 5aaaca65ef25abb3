// state.hpp - what the phases share while a triangulation is built.
#pragma once

#include <cstddef>
#include <atomic>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "dt3/triangulate.hpp"
#include "mesh/tet_mesh.hpp"
#include "order/packed_ids.hpp"
#include "parallel/memory.hpp"
#include "parallel/parallel.hpp"
#include "predicates/predicates.hpp"

namespace dt3 {

inline constexpr TetId kInserted = 0xFFFFFFFFu;  // loc of a vertex already in the mesh
inline constexpr double kOrigin[3] = {0, 0, 0};

// Tets the next flip pass tests, each with the mask of its facets that may be non-Delaunay.
struct ActiveSet {
  std::vector<TetId> tets;
  std::vector<std::uint8_t> masks;
  std::size_t split_entries = 0;  // leading entries: 4 per 1-4 split, in point id order
};

struct FlipWork;  // flip.cpp's working lists, kept across rounds
struct FlipWorkDeleter {
  void operator()(FlipWork* w) const;
};

struct DelaunayState {
  Runtime rt;
  InsertionRule rule = InsertionRule::kCircumcenter;
  FillVector<double> pts;          // 3 per vertex: distinct points in space-filling-curve order
  PackedIds orig;                 // per vertex: its input index
  // (input index, input index kept for it) of each merged duplicate, in input order; the
  // output builds tri.vertex_map from it, so that no per-input-point map lives beside the mesh
  std::vector<std::pair<std::uint32_t, std::uint32_t>> merged;
  std::size_t inputs = 0;  // input points, duplicates included
  Predicates pred{kOrigin, kOrigin};  // replaced by the bounding box in set-up
  TetMesh mesh;
  std::vector<TetId> free_slots;    // dead slots to reuse, most recent last

  BigVector<TetId> loc;             // per vertex: the tet holding it, or kInserted
  BigVector<std::uint8_t> nonstrict;  // per vertex: lies on the boundary of loc (no 1-4)
  BigVector<VertexId> pending;      // vertices of the active levels not yet inserted, by id
  BigVector<std::uint8_t> level;    // per vertex: its batch (batches.hpp); highest first
  int active_level = 0;
  std::vector<TetId> suspects;        // tets left with an unflippable non-Delaunay facet

  // Scratch sized to the mesh, reused across rounds.
  std::vector<std::uint64_t> vote;      // per tet: insertion vote, then the flip passes' vote
  std::uint8_t vote_stamp = 0;          // the insertion round's stamp in its vote keys
  std::vector<std::int32_t> owner;    // per tet: index of the split/flip consuming it, or -1
  bool flip_scratch = true;  // the flip kernel: vote, owner, flip_epoch, nonstrict (set before set-up)
  BigVector<std::uint8_t> vertex_mark;  // cavity kernel, per vertex: id on a cavity's boundary
  double cavity_rate = 7.0;  // cavity kernel: slots per point of a batch (cavity_parallel.cpp)
  // Cavity kernel (cavity_parallel.cpp): per thread, the pace to cut the next batch's runs
  // by (relative: 1 = the mean), and the seconds per point each run of the last batch took.
  std::vector<double> run_pace, pace_seen;
  bool check_cavities = false;  // cavity kernel: check each new tet's orientation (Options::check)
  std::vector<std::uint32_t> scan;
  std::vector<std::uint8_t> flip_epoch;  // per tet: (flip phase number mod 256) that last wrote it
  std::uint32_t flip_phases = 0;
  std::unique_ptr<FlipWork, FlipWorkDeleter> flip_work;

  // Point location fallbacks (a point not among the candidate tets): walks, and full scans
  // when a walk fails on a mesh that is not yet Delaunay.
  mutable std::atomic<std::uint64_t> located_by_walk{0}, located_by_scan{0};

  std::size_t vertices() const { return orig.size(); }
  const double* point(VertexId v) const { return pts.data() + 3 * std::size_t{v}; }

  // Takes k slots (dead ones first), growing the mesh and the per-tet scratch arrays.
  void allocate(std::size_t k, std::vector<TetId>& out);
  // Appends k dead slots (growing the scratch arrays too); returns the first.
  TetId grow(std::size_t k);
};

// Set-up: validates, sorts and deduplicates the input, builds the first tetrahedron and its
// four ghosts, assigns the batches (assign_levels) and locates the first batch's points.
// Fills s.merged and tri.duplicates.
void setup_phase(DelaunayState& s, const double* xyz, std::size_t n, Triangulation& tri);

// The input's bounding box, after every coordinate is checked (kInvalidInput naming the first
// unsupported one, kDegenerate for fewer than 4 points): set-up's first step.
struct Box {
  double lo[3], hi[3];
};
Box checked_bounding_box(const Runtime& rt, const double* xyz, std::size_t n);

// One insertion round; returns the number of points inserted. The new tets go to `touched`,
// each with its outer facet (the one the split did not make) as the facet to test.
std::size_t insertion_round(DelaunayState& s, ActiveSet& touched);

// Flips until no facet among `active` (and the tets the flips create) can flip, then moves
// every pending point whose tet changed to the tet that now holds it.
void flip_phase(DelaunayState& s, ActiveSet& active, RoundStats& stats);

// The tet among cands[0..k) that holds q (inside a real tet, or strictly beyond a ghost's hull
// facet), else by walking from cands[0], else by a scan of all tets. *on_boundary tells whether
// q lies on the boundary of the real tet found. Throws kInternal if no tet holds q.
TetId locate(const DelaunayState& s, const TetId* cands, int k, const double* q, bool* on_boundary);

// Links every pair of facets of `tets` that hold the same three vertices (small sets only).
void link_matching(TetMesh& mesh, const TetId* tets, std::size_t k);

// Cavity (Bowyer-Watson) insertion of the vertices still pending, one by one; the mesh must be
// Delaunay. Returns the number inserted.
std::size_t insert_remaining(DelaunayState& s);

}  // namespace dt3
