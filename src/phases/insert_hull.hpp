// insert_hull.hpp - inserting a point outside the hull: it takes over the patch of hull
// facets it sees, in the same round as the 1-4 splits inside.
#pragma once

#include "phases/state.hpp"

namespace dt3 {

inline constexpr int kMaxPatch = 32;    // hull facets one point may see in one round
inline constexpr int kMaxHorizon = 40;  // edges around them

// The ghosts whose hull facet q lies strictly beyond (a connected patch, found from q's own
// ghost across hull edges), the horizon (patch facets whose neighbour q does not see) and
// the ring (those neighbours). False when the patch is too large: q waits a round.
struct HullPatch {
  TetId ghost[kMaxPatch];
  FacetRef horizon[kMaxHorizon];
  TetId ring[kMaxHorizon];
  int size = 0, edges = 0, rings = 0;
};
bool hull_patch(const DelaunayState& s, TetId t, const double* q, HullPatch& p);

// Replaces the patch by the fan from p: each patch ghost (F, infinite) becomes the real tet
// (F, p) in place, and each horizon edge gets a new ghost (edge, p) in fresh[0..edges).
// The caller has won every ghost of the patch and the ring for p (no other writer).
void insert_hull_point(DelaunayState& s, VertexId p, const HullPatch& hp, const TetId* fresh);

}  // namespace dt3
