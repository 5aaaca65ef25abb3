// batches.hpp - biased randomized insertion order (BRIO): the points enter the rounds in
// batches of growing size, so that no round pays for points it cannot insert yet.
#pragma once

#include <optional>

#include "phases/state.hpp"

namespace dt3 {

// In set-up, before the first batch is located (loc marks the first tet's corners): gives
// every vertex a level from a hash of its id (level >= k with probability 8^-k, capped so the
// first batch has a few hundred points or more) and puts the top level's other vertices in
// pending.
void assign_levels(DelaunayState& s);

// Adds the next level's vertices to the pending list (which stays sorted by id), each
// located by a walk from a tet of the inserted vertex just before it in curve order.
// Returns false when every level is in already. Without locate_points, loc is only that
// starting tet, near the vertex but not holding it (the cavity kernel walks from there).
bool activate_next_level(DelaunayState& s, bool locate_points = true);

// The last batch without a list or a location per vertex: it holds every vertex not yet
// inserted, and each starts from the tet of the inserted vertex before it in curve order,
// as activate_next_level() would give. At 1M points that is 1 MB instead of 7.5 (loc and
// pending), at the moment the mesh grows to its full size.
struct LastBatch {
  BigVector<VertexId> in;   // the inserted vertices, by id
  BigVector<TetId> tet;     // tet[j]: a tet of in[j] (or of the one before it, if it has none)
  TetId before_all = 0;     // the start of the vertices before in[0]: the first known tet
  std::size_t vertices = 0;
  std::size_t size() const { return vertices - in.size(); }
  // The k-th (from 0) vertex not inserted; k < size().
  VertexId nth(std::size_t k) const;
  // The start of vertex v (not inserted): the tet of the last inserted vertex before it.
  TetId start_of(VertexId v) const;
};

// Activates the last level (s.active_level must be 1) as a LastBatch, and frees loc,
// pending and level (loc comes back only for points the batch leaves).
LastBatch activate_last_level(DelaunayState& s);

// The cavity kernel's next batch (s.active_level > 0): the last as a LastBatch, returned; the
// others in pending, each with its start tet in loc (activate_next_level without locating).
std::optional<LastBatch> activate_next_cavity_batch(DelaunayState& s);

}  // namespace dt3
