// batches.hpp - biased randomized insertion order (BRIO): the points enter the rounds in
// batches of growing size, so that no round pays for points it cannot insert yet.
#pragma once

#include "phases/state.hpp"

namespace dt3 {

// After set-up: gives every vertex a level from a hash of its id (level >= k with
// probability 8^-k, capped so the first batch has a few hundred points or more) and keeps
// only the top level pending.
void assign_levels(DelaunayState& s);

// Adds the next level's vertices to the pending list (which stays sorted by id), each
// located by a walk from a tet of the inserted vertex just before it in curve order.
// Returns false when every level is in already. Without locate_points, loc is only that
// starting tet, near the vertex but not holding it (the cavity kernel walks from there).
bool activate_next_level(DelaunayState& s, bool locate_points = true);

}  // namespace dt3
