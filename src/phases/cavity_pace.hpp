// cavity_pace.hpp - where the cavity kernel cuts a batch into runs, by the threads' paces
// (the cores of the machine measured did not always run at one speed).
#pragma once

#include <cstddef>
#include <vector>

#include "phases/state.hpp"

namespace dt3 {

// After a batch's first pass: s.run_pace for the next batch from the seconds per point each
// run took (`now`, one per run; `fewest` points in the smallest run) and the batch before's,
// kept in s.pace_seen (the rule is in cavity_pace.cpp).
void next_run_pace(DelaunayState& s, std::vector<double> now, std::size_t fewest);

// Where the runs' shares of a batch end, as fractions (parts + 1 of them, 0 to 1), by
// s.run_pace.
std::vector<double> run_shares(const DelaunayState& s, int parts);

// Paces relative to their mean, 1.0 where within 5% of it (noise).
std::vector<double> relative_paces(std::vector<double> p);

// The last batch's second step (cavity_parallel.cpp, two_step_pass): run k did the batch's
// points [from_k, to_k) in the first, at `pace` (seconds a point, or relative); the cuts (0 =
// cut_0 <= to_0 <= cut_1 <= from_1 ... cut_parts = np) that leave each run [cut_k, from_k)
// and [to_k, cut_k+1), in proportion to its speed (none under 3/4 of the fastest's share).
std::vector<std::size_t> balanced_cuts(const std::vector<std::size_t>& from, const std::vector<std::size_t>& to,
                                       const std::vector<double>& pace, std::size_t np);

}  // namespace dt3
