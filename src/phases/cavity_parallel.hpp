// cavity_parallel.hpp - the cavity kernel (Bowyer-Watson insertion in parallel ranges).
#pragma once

#include <vector>

#include "phases/batches.hpp"
#include "phases/cavity_pace.hpp"
#include "phases/state.hpp"

namespace dt3 {

struct CavityBatchStats {
  std::size_t slab = 0;    // points whose cavity crossed a range's border: the second pass
  std::size_t slab_again = 0;  // ... and then a slab's border too: slabs across it
  std::size_t serial = 0;  // ... and left by the slabs: in one by one
  std::size_t sorted = 0;  // cavities too big for the pairing table, paired by a sort
  std::vector<std::size_t> run_points;  // per run of the first pass, its points (cut by pace;
                                        // the last batch's: by its second step's cuts)
};

// The last batch goes in two steps, cut again by the paces of the first (cavity_parallel.cpp,
// two_step_pass), from this many points a run on: as pacing (cavity_pace.cpp), only where
// the runs are large enough for a cut by time to pay, so that the tets of smaller inputs come
// out in the same order from run to run (with the same thread count); the set of tets is the
// same whatever the cut.
constexpr std::size_t kTwoStepRun = 32768;

// Inserts every pending point (one batch, sorted by id, each with a start tet in loc), or
// with `last` every point of the last batch, into a mesh that is exactly Delaunay, which it
// stays; pending is empty afterwards. max_runs > 0 caps the first pass's runs (1: one run
// that holds every tet, for a batch in a mesh too small to share out).
CavityBatchStats insert_batch_by_cavity(DelaunayState& s, LastBatch* last = nullptr, int max_runs = 0);

}  // namespace dt3
