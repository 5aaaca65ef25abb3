// cavity_parallel.hpp - the cavity kernel (Bowyer-Watson insertion in parallel ranges).
#pragma once

#include <vector>

#include "phases/batches.hpp"
#include "phases/state.hpp"

namespace dt3 {

struct CavityBatchStats {
  std::size_t slab = 0;    // points whose cavity crossed a range's border: the second pass
  std::size_t serial = 0;  // ... and then a slab's border too: in one by one
  std::size_t sorted = 0;  // cavities too big for the pairing table, paired by a sort
  std::vector<std::size_t> run_points;  // per run of the first pass, its points (cut by pace)
};

// Inserts every pending point (one batch, sorted by id, each with a start tet in loc), or
// with `last` every point of the last batch, into a mesh that is exactly Delaunay, which it
// stays; pending is empty afterwards. max_runs > 0 caps the first pass's runs (1: one run
// that holds every tet, for a batch in a mesh too small to share out).
CavityBatchStats insert_batch_by_cavity(DelaunayState& s, LastBatch* last = nullptr, int max_runs = 0);

// After a batch's first pass: s.run_pace for the next batch from the seconds per point each
// run took (`now`, one per run; `fewest` points in the smallest run) and the batch before's,
// kept in s.pace_seen (the rule is in cavity_parallel.cpp).
void next_run_pace(DelaunayState& s, std::vector<double> now, std::size_t fewest);

}  // namespace dt3
