// cavity_pace.cpp - see cavity_pace.hpp.
#include "phases/cavity_pace.hpp"

#include <algorithm>
#include <cmath>

namespace dt3 {

// The pace to cut the next batch by, from this batch's (`now`: seconds per point per run) and
// the batch before's (s.pace_seen): a thread's pace relative to the mean counts only where it
// was more than 5% off in both batches, on the same side (the one nearer the mean is taken),
// and only after a batch of kPacedRun points or more in every run. One batch alone misled:
// at 1M uniform points a thread took 3.42 us a point in the second batch against the other's
// 2.28, then both 2.11-2.15 in the third, so the cut by the second left one core idle for
// 0.29 s of its 1.08 (in the same process the first batch had the other thread the slower:
// 5.47 against 4.97 us). Within 5% the paces are noise (second batches 0-3% apart, the
// third's runs then 0-4% apart in either direction).
namespace {
constexpr std::size_t kPacedRun = 32768, kWitnessRun = 4096;
constexpr double kPaceNoise = 0.05;

void to_relative(std::vector<double>& p) {
  double mean = 0;
  for (double x : p) mean += x / double(p.size());
  for (double& x : p) x = mean > 0 ? x / mean : 1.0;
}

// A run's share of the work by its pace: 1 / pace, never under 3/4 of the largest (a
// share cut by one odd measure stays near even); all 1 unless every pace is positive.
std::vector<double> speed_weights(const std::vector<double>& pace) {
  std::vector<double> w(pace.size(), 1.0);
  if (pace.empty() || !std::all_of(pace.begin(), pace.end(), [](double p) { return p > 0; })) return w;
  for (std::size_t k = 0; k < pace.size(); ++k) w[k] = 1.0 / pace[k];
  const double top = *std::max_element(w.begin(), w.end());
  for (double& x : w) x = std::max(x, top * 0.75);
  return w;
}

}  // namespace

std::vector<double> relative_paces(std::vector<double> p) {
  to_relative(p);
  for (double& x : p) x = std::fabs(x - 1) > kPaceNoise ? x : 1.0;
  return p;
}

void next_run_pace(DelaunayState& s, std::vector<double> now, std::size_t fewest) {
  if (fewest < kWitnessRun) return;
  std::vector<double> was = std::move(s.pace_seen);
  s.pace_seen = now;
  if (fewest < kPacedRun || was.size() != now.size()) return;
  to_relative(now), to_relative(was);
  for (std::size_t k = 0; k < now.size(); ++k) {
    const double a = now[k] - 1, b = was[k] - 1;
    const bool off = (a > kPaceNoise && b > kPaceNoise) || (a < -kPaceNoise && b < -kPaceNoise);
    now[k] = off ? 1 + (std::fabs(a) < std::fabs(b) ? a : b) : 1.0;
  }
  s.run_pace = std::move(now);
}

// Where the runs' shares of a batch end, as fractions (parts + 1 of them, from 0 to 1), in
// proportion to each thread's speed (s.run_pace). Points cost about the same on either side
// of a border, but this machine's two cores did not always run at one speed: in some
// processes, at 1M uniform points, one thread took 2.20-2.25 us a point in every batch and
// the other 2.65-2.82 (which of them was the slower changed from run to run), so with equal
// shares one core idled for up to a quarter of the batch. A share is never under 3/4 of the
// largest. The slab pass's slabs stay even: each takes what its run left of its slots, and
// slabs cut by the paces left about 1 MB of them dead at 1M points.
std::vector<double> run_shares(const DelaunayState& s, int parts) {
  const std::vector<double> w = s.run_pace.size() == static_cast<std::size_t>(parts)
                                    ? speed_weights(s.run_pace)
                                    : std::vector<double>(parts, 1.0);
  std::vector<double> end(parts + 1, 0.0);
  for (int k = 0; k < parts; ++k) end[k + 1] = end[k] + w[k];
  for (double& x : end) x /= end[parts];
  end[parts] = 1.0;
  return end;
}

std::vector<std::size_t> balanced_cuts(const std::vector<std::size_t>& from, const std::vector<std::size_t>& to,
                                       const std::vector<double>& pace, std::size_t np) {
  const int parts = static_cast<int>(from.size());
  const std::vector<double> w = speed_weights(pace);
  double rest = double(np), sum = 0;
  for (int k = 0; k < parts; ++k) rest -= double(to[k] - from[k]), sum += w[k];
  std::vector<std::size_t> cut(parts + 1, 0);
  cut[parts] = np;
  for (int k = 0; k + 1 < parts; ++k) {
    const double want = rest * w[k] / sum, before = double(from[k] - cut[k]);
    const auto c = to[k] + static_cast<std::size_t>(std::max(0.0, want - before));
    cut[k + 1] = std::clamp(c, to[k], from[k + 1]);
  }
  return cut;
}

}  // namespace dt3
