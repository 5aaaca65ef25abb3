// flip_local.hpp - per-thread local flipping, the first schedule of every flip phase.
#pragma once

#include <vector>

#include "phases/state.hpp"

namespace dt3 {

// Takes every flip that one thread can take alone, depth first from each tet of `active`
// (see flip_local.cpp), stamping the tets it makes with `epoch`. On return `active` holds
// what is left for the vote passes: tets that span two threads' ranges, and facets that could
// not flip yet. Slots it killed or did not use go to `dead`, for release after relocation.
void flip_locally(DelaunayState& s, ActiveSet& active, std::uint8_t epoch, RoundStats& stats,
                  std::vector<TetId>& dead);

}  // namespace dt3
