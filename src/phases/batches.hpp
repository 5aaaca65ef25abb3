// batches.hpp - biased randomized insertion order (BRIO): the points enter the rounds in
// batches of growing size, so that no round pays for points it cannot insert yet.
#pragma once

#include <atomic>
#include <optional>

#include "phases/state.hpp"

namespace dt3 {

// In set-up, before the first batch is located (loc marks the first tet's corners): gives
// every vertex a level from a hash of its id (level >= k with probability 8^-k, capped so the
// first batch has a few hundred points or more), adds the hull seeds to the first batch for
// the flip kernel (s.flip_scratch), and puts the top level's other vertices in pending.
void assign_levels(DelaunayState& s);

// Adds the next level's vertices to the pending list (which stays sorted by id), each
// located by a walk from a tet of the inserted vertex just before it in curve order.
// Returns false when every level is in already. Without locate_points, loc is only that
// starting tet, near the vertex but not holding it (the cavity kernel walks from there).
bool activate_next_level(DelaunayState& s, bool locate_points = true);

// The last batch without a list or a location per vertex: it holds every vertex not yet
// inserted, known from a bitmap of the inserted ones. Each group of 64 vertices has a start:
// the tet of the last inserted vertex before the group (the cavity kernel walks from the
// last insertion as a rule; a start serves only a run's first point and a point whose walk
// from there failed). At 1M points that is 0.25 MB instead of 7.5 (loc and pending), or 1 MB
// (a list of the inserted vertices with a tet each), at the moment the mesh grows to its
// full size. The batch's passes keep what they leave here too: the bits of the points they
// put in and, as a group's start, a tet near where a run stopped the group's points.
class LastBatch {
 public:
  static constexpr std::size_t kGroup = 64;
  // Empty, for `vertices` vertices; `before_all` starts the vertices before every inserted one.
  void reset(std::size_t vertices, TetId before_all);
  // Marks v inserted, with t a tet of it; in increasing order of v.
  void add_inserted(VertexId v, TetId t);
  // After the last add_inserted(): the groups' starts and counts.
  void finish();

  bool inserted(VertexId v) const { return word(v / kGroup) >> (v % kGroup) & 1; }
  // The batch's passes mark what they put in here (from several threads at once: the words
  // at the runs' borders and all of them in the slab pass are shared, so every access in a
  // pass is atomic; relaxed, as each thread reads back only its own vertices' bits). size()
  // still counts the vertices of the activation.
  void put_in(VertexId v) {
    std::atomic_ref<std::uint64_t>(bits_[v / kGroup]).fetch_or(std::uint64_t{1} << (v % kGroup), std::memory_order_relaxed);
  }
  // Bit v % 64 of word g = v / 64: v is in (and so are the bits past the last vertex).
  std::uint64_t word(std::size_t g) const {
    return std::atomic_ref<std::uint64_t>(const_cast<std::uint64_t&>(bits_[g])).load(std::memory_order_relaxed);
  }
  std::size_t vertices() const { return vertices_; }
  std::size_t size() const { return vertices_ - inserted_; }  // the vertices not inserted
  // The k-th (from 0) vertex not inserted; k < size().
  VertexId nth(std::size_t k) const;
  // The start of v's group (see above).
  TetId start_of(VertexId v) const { return start_[v / kGroup]; }
  // Group g's start, for a pass to check (each group belongs to the run that holds its first
  // vertex).
  TetId& group_start(std::size_t g) { return start_[g]; }
  std::size_t groups() const { return start_.size(); }

 private:
  BigVector<std::uint64_t> bits_;        // bit v % 64 of word v / 64: v is inserted
  BigVector<TetId> start_;               // per group (before finish(): its last inserted's tet)
  BigVector<std::uint32_t> free_before_;  // per group: the vertices not inserted before it
  TetId before_all_ = 0;
  std::size_t vertices_ = 0, inserted_ = 0;
};

// Activates the last level (s.active_level must be 1) as a LastBatch, and frees loc,
// pending and level (loc comes back only for points the batch leaves).
LastBatch activate_last_level(DelaunayState& s);

// The cavity kernel's next batch (s.active_level > 0): the last as a LastBatch, returned; the
// others in pending, each with its start tet in loc (activate_next_level without locating).
std::optional<LastBatch> activate_next_cavity_batch(DelaunayState& s);

}  // namespace dt3
