// cavity_parallel.hpp - the cavity kernel (Bowyer-Watson insertion in parallel ranges).
#pragma once

#include "phases/state.hpp"

namespace dt3 {

// Inserts every pending point (one batch, sorted by id, each with a located tet) into a mesh
// that is exactly Delaunay, which it stays; pending is empty afterwards. Returns how many
// points crossed a range's border and went in one by one (see cavity_parallel.cpp).
std::size_t insert_batch_by_cavity(DelaunayState& s);

}  // namespace dt3
