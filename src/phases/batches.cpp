// batches.cpp - see batches.hpp.
//
// Why: the paper locates every point from the start and, after every round, moves every
// uninserted point to its new tet, although the early rounds insert only a few of them. With
// levels, a point is located once when its batch starts (close to an inserted neighbour in
// curve order, so the walk is short) and moved only during its own batch's rounds. Each tet
// still inserts the point of its own batch nearest its circumcenter; the result does not
// depend on the order (the perturbed Delaunay triangulation is unique).
//
// Invariants: pending holds exactly the uninserted vertices of the active levels, sorted by
// id, each with a valid loc (the flip phase's ranges rely on the sorted order).
#include "phases/batches.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace dt3 {

namespace {

constexpr TetId kNoVertexTet = 0xFFFFFFFFu;
constexpr std::size_t kFirstBatch = 512;  // the top level holds about this many points or more

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finalizer: a fixed, portable hash
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

void atomic_max_tet(TetId& word, TetId value) {  // kNoVertexTet counts as below every tet
  std::atomic_ref<TetId> a(word);
  TetId cur = a.load(std::memory_order_relaxed);
  while ((cur == kNoVertexTet || cur < value) &&
         !a.compare_exchange_weak(cur, value, std::memory_order_relaxed)) {
  }
}

// A tet of each inserted vertex: the largest id among its real tets (deterministic).
BigVector<TetId> tet_of_each_vertex(const DelaunayState& s) {
  BigVector<TetId> vtet(s.vertices(), kNoVertexTet);
  parallel_for(s.rt, s.mesh.size(), [&](std::size_t i) {
    const TetId t = static_cast<TetId>(i);
    if (s.mesh.is_dead(t) || s.mesh.is_ghost(t)) return;
    for (int k = 0; k < 4; ++k) atomic_max_tet(vtet[s.mesh.vertex(t, k)], t);
  });
  return vtet;
}

// Hull seeds: the vertex farthest from the bounding box's centre in each cell of a cube map
// of directions (6 faces of g x g cells, g^2 about sqrt(n) / 1.5 and g <= 32: 4704 cells at
// 1.4M points). They lie near the hull of the whole input, and they join the first batch.
//
// Why: a point outside the current hull can only be inserted together with its whole patch
// of visible hull facets and the ring around it (insert.cpp), so while the hull is small
// only a handful of such points go in per round and the hull lags behind the interior. On a
// spherical shell (1.4M points) a third of the pending points were outside a hull of ~170
// facets for a hundred rounds of ~5 hull insertions each. With the seeds the hull is nearly
// the final one before the big batches start.
std::vector<VertexId> hull_seeds(const DelaunayState& s, int g) {
  const std::size_t nv = s.vertices();
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = hi[k] = s.point(0)[k];
  for (VertexId v = 1; v < nv; ++v)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], s.point(v)[k]), hi[k] = std::max(hi[k], s.point(v)[k]);
  double c[3];
  for (int k = 0; k < 3; ++k) c[k] = 0.5 * (lo[k] + hi[k]);
  const std::size_t cells = 6 * std::size_t(g) * g;
  std::vector<double> best(cells, -1.0);
  std::vector<VertexId> who(cells, kGhostVertex);
  for (VertexId v = 0; v < nv; ++v) {  // ties to the lowest id: the loop runs in id order
    double d[3], a[3];
    for (int k = 0; k < 3; ++k) d[k] = s.point(v)[k] - c[k], a[k] = std::fabs(d[k]);
    const int m = a[0] >= a[1] ? (a[0] >= a[2] ? 0 : 2) : (a[1] >= a[2] ? 1 : 2);
    if (a[m] == 0) continue;
    auto cell_of = [&](double x) {
      return std::min(g - 1, static_cast<int>((x / a[m] + 1) * 0.5 * g));
    };
    const std::size_t cell =
        (2 * m + (d[m] < 0)) * std::size_t(g) * g + cell_of(d[(m + 1) % 3]) * g + cell_of(d[(m + 2) % 3]);
    const double r = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (r > best[cell]) best[cell] = r, who[cell] = v;
  }
  std::vector<VertexId> out;
  for (VertexId v : who)
    if (v != kGhostVertex) out.push_back(v);
  return out;
}

}  // namespace

void assign_levels(DelaunayState& s) {
  const std::size_t nv = s.vertices();
  int top = 0;
  while (top < 10 && (nv >> (3 * (top + 1))) >= kFirstBatch) ++top;
  s.level.resize(nv);
  parallel_for(s.rt, nv, [&](std::size_t v) {
    int z = __builtin_ctzll(mix(v) | (1ull << 63)) / 3;
    s.level[v] = static_cast<std::uint8_t>(std::min(z, top));
  });
  s.active_level = top;
  if (top > 0) {
    const int g = std::clamp(static_cast<int>(std::lround(std::sqrt(std::sqrt(double(nv)) / 1.5))), 1, 32);
    for (VertexId v : hull_seeds(s, g)) s.level[v] = static_cast<std::uint8_t>(top);
  }
  s.pending.clear();
  for (VertexId v = 0; v < nv; ++v)
    if (s.level[v] == top && s.loc[v] != kInserted) s.pending.push_back(v);
}

bool activate_next_level(DelaunayState& s, bool locate_points) {
  if (s.active_level == 0) return false;
  const int lv = --s.active_level;
  const std::size_t nv = s.vertices();
  BigVector<TetId> vtet = tet_of_each_vertex(s);
  // Each new vertex starts at the inserted vertex before it in curve order (the first
  // inserted one for those before every inserted vertex).
  BigVector<VertexId> fresh;
  BigVector<TetId> start;
  TetId last = kNoVertexTet, first_known = kNoVertexTet;
  for (VertexId v = 0; v < nv; ++v) {
    if (s.loc[v] == kInserted && vtet[v] != kNoVertexTet) {
      last = vtet[v];
      if (first_known == kNoVertexTet) first_known = last;
    }
    if (s.level[v] != lv || s.loc[v] == kInserted) continue;  // (the first tet's corners)
    fresh.push_back(v);
    start.push_back(last);
  }
  parallel_for(s.rt, fresh.size(), [&](std::size_t i) {
    VertexId v = fresh[i];
    TetId t = start[i] != kNoVertexTet ? start[i] : first_known;
    if (!locate_points) return void(s.loc[v] = t);
    bool boundary = false;
    s.loc[v] = locate(s, &t, 1, s.point(v), &boundary);
    s.nonstrict[v] = boundary;
  });
  BigVector<VertexId> merged(s.pending.size() + fresh.size());
  std::merge(s.pending.begin(), s.pending.end(), fresh.begin(), fresh.end(), merged.begin());
  s.pending.swap(merged);
  return true;
}

VertexId LastBatch::nth(std::size_t k) const {
  // free_below(x) = the vertices below x not inserted; the answer is the first x with
  // free_below(x + 1) = k + 1.
  auto free_below = [&](std::size_t x) {
    return x - static_cast<std::size_t>(std::lower_bound(in.begin(), in.end(), x) - in.begin());
  };
  std::size_t lo = 0, hi = vertices;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (free_below(mid + 1) >= k + 1) hi = mid;
    else lo = mid + 1;
  }
  return static_cast<VertexId>(lo);
}

TetId LastBatch::start_of(VertexId v) const {
  const auto j = std::lower_bound(in.begin(), in.end(), v) - in.begin();
  return j == 0 ? before_all : tet[static_cast<std::size_t>(j - 1)];
}

std::optional<LastBatch> activate_next_cavity_batch(DelaunayState& s) {
  if (s.active_level == 1) return activate_last_level(s);
  activate_next_level(s, false);
  return std::nullopt;
}

LastBatch activate_last_level(DelaunayState& s) {
  LastBatch b;
  b.vertices = s.vertices();
  {
    const BigVector<TetId> vtet = tet_of_each_vertex(s);
    // Sized first: grown by doubling, the two lists left 1 MB of freed blocks in the heap
    // (resident, at the peak of the run) at 1M points.
    const auto inserted = static_cast<std::size_t>(std::count(s.loc.begin(), s.loc.end(), kInserted));
    b.in.reserve(inserted), b.tet.reserve(inserted);
    TetId last = kNoVertexTet, first_known = kNoVertexTet;
    for (VertexId v = 0; v < b.vertices; ++v) {
      if (s.loc[v] != kInserted) continue;
      if (vtet[v] != kNoVertexTet) last = vtet[v];
      if (first_known == kNoVertexTet) first_known = last;
      b.in.push_back(v);
      b.tet.push_back(last);
    }
    for (TetId& t : b.tet) {  // (none in practice: every inserted vertex has a tet)
      if (t != kNoVertexTet) break;
      t = first_known;
    }
    b.before_all = first_known;
  }
  BigVector<TetId>().swap(s.loc);
  BigVector<VertexId>().swap(s.pending);
  BigVector<std::uint8_t>().swap(s.level);
  s.active_level = 0;
  return b;
}

}  // namespace dt3
