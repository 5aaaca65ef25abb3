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
  // In huge pages: faulted in 4 KiB pages, the 4 MB of 1M points took 12 ms of each batch's
  // activation.
  BigVector<TetId> vtet;
  reserve_scratch(vtet, s.vertices());
  vtet.resize(s.vertices(), kNoVertexTet);
  // In descending order: the first tet of a vertex that a thread meets is its largest there,
  // so the later ones fail the relaxed test and cost no exchange (ascending, nearly every one
  // did).
  const std::size_t slots = s.mesh.size();
  parallel_for(s.rt, slots, [&](std::size_t i) {
    const TetId t = static_cast<TetId>(slots - 1 - i);
    if (s.mesh.is_dead(t) || s.mesh.is_ghost(t)) return;
    for (int k = 0; k < 4; ++k) atomic_max_tet(vtet[s.mesh.vertex(t, k)], t);
  });
  return vtet;
}

// Hull seeds: the vertex farthest from the bounding box's centre in each cell of a cube map
// of directions (6 faces of g x g cells, g^2 about sqrt(n) / 1.5 and g <= 32: 4704 cells at
// 1.4M points). They lie near the hull of the whole input, and they join the flip kernel's
// first batch.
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

// The vertices of level lv not inserted yet, in id order (fresh), each with the tet of the
// inserted vertex before it (start; kNoVertexTet before the first). Returns the first
// inserted vertex's tet. Two scans over chunks of ids: the counts and each chunk's last
// known tet, then (after a prefix over the chunks) the lists.
TetId new_vertex_starts(const DelaunayState& s, const BigVector<TetId>& vtet, int lv, BigVector<VertexId>& fresh,
                        BigVector<TetId>& start) {
  const std::size_t nv = s.vertices();
  const std::size_t chunks = std::max<std::size_t>(1, std::min<std::size_t>(64, nv / 16384));
  auto lo = [&](std::size_t c) { return nv * c / chunks; };
  auto known = [&](std::size_t v) { return s.loc[v] == kInserted && vtet[v] != kNoVertexTet; };
  auto is_fresh = [&](std::size_t v) { return s.level[v] == lv && s.loc[v] != kInserted; };
  std::vector<std::size_t> count(chunks + 1, 0);
  std::vector<TetId> first(chunks, kNoVertexTet), last(chunks, kNoVertexTet);
  parallel_blocks(s.rt, chunks, [&](std::size_t c) {  // (in locals: the entries share lines)
    TetId f = kNoVertexTet, l = kNoVertexTet;
    std::size_t k = 0;
    for (std::size_t v = lo(c); v < lo(c + 1); ++v) {
      if (known(v)) {
        l = vtet[v];
        if (f == kNoVertexTet) f = l;
      }
      k += is_fresh(v);
    }
    first[c] = f, last[c] = l, count[c + 1] = k;
  });
  TetId first_known = kNoVertexTet, running = kNoVertexTet;
  std::vector<TetId> entry(chunks);
  for (std::size_t c = 0; c < chunks; ++c) {
    count[c + 1] += count[c];
    entry[c] = running;
    if (last[c] != kNoVertexTet) running = last[c];
    if (first_known == kNoVertexTet) first_known = first[c];
  }
  // (on whole huge pages: a batch's list in 4 KiB pages was a fault per 4 KiB, 9.4 us each
  // here, and the lists live only through the activation)
  reserve_scratch(fresh, count[chunks]), reserve_scratch(start, count[chunks]);
  fresh.resize(count[chunks]);
  start.resize(count[chunks]);
  parallel_blocks(s.rt, chunks, [&](std::size_t c) {
    TetId at = entry[c];
    std::size_t k = count[c];
    for (std::size_t v = lo(c); v < lo(c + 1); ++v) {
      if (known(v)) at = vtet[v];
      if (is_fresh(v)) fresh[k] = static_cast<VertexId>(v), start[k++] = at;
    }
  });
  return first_known;
}

}  // namespace

void assign_levels(DelaunayState& s) {
  const std::size_t nv = s.vertices();
  int top = 0;
  while (top < 10 && (nv >> (3 * (top + 1))) >= kFirstBatch) ++top;
  reserve_scratch(s.level, nv);
  s.level.resize(nv);
  parallel_for(s.rt, nv, [&](std::size_t v) {
    int z = __builtin_ctzll(mix(v) | (1ull << 63)) / 3;
    s.level[v] = static_cast<std::uint8_t>(std::min(z, top));
  });
  s.active_level = top;
  // The cavity kernel inserts a point outside the hull as any other (its cavity takes the
  // ghost tets that see it), so it does without the seeds: at 1M points they cost 0.03 s of
  // set-up and 0.04 s of the first batch (4,000 points more, one by one, into a small mesh),
  // and saved no work later (without: 3% fewer orientation tests, 0.3-1% more insphere).
  if (top > 0 && s.flip_scratch) {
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
  BigVector<TetId> vtet = tet_of_each_vertex(s);
  // Each new vertex starts at the inserted vertex before it in curve order (the first
  // inserted one for those before every inserted vertex), found in chunks of ids on every
  // thread: one scan of all the vertices on one thread took 7 ms of the third batch's
  // activation at 1M uniform points (2 threads: the activation 10.5 -> 8.4 ms).
  BigVector<VertexId> fresh;
  BigVector<TetId> start;
  const TetId first_known = new_vertex_starts(s, vtet, lv, fresh, start);
  parallel_for(s.rt, fresh.size(), [&](std::size_t i) {
    VertexId v = fresh[i];
    TetId t = start[i] != kNoVertexTet ? start[i] : first_known;
    if (!locate_points) return void(s.loc[v] = t);
    bool boundary = false;
    s.loc[v] = locate(s, &t, 1, s.point(v), &boundary);
    s.nonstrict[v] = boundary;
  });
  BigVector<VertexId> merged;
  reserve_populated(merged, s.pending.size() + fresh.size());
  merged.resize(s.pending.size() + fresh.size());
  std::merge(s.pending.begin(), s.pending.end(), fresh.begin(), fresh.end(), merged.begin());
  s.pending.swap(merged);
  return true;
}

void LastBatch::reset(std::size_t vertices, TetId before_all) {
  vertices_ = vertices, inserted_ = 0, before_all_ = before_all;
  const std::size_t g = (vertices + kGroup - 1) / kGroup;
  reserve_populated(bits_, g), reserve_populated(start_, g);
  bits_.assign(g, 0);
  start_.assign(g, kNoVertexTet);
  free_before_.clear();
  // The bits past the last vertex count as inserted, so that no one takes them for free ones.
  if (vertices % kGroup) bits_[g - 1] = ~std::uint64_t{0} << (vertices % kGroup);
}

void LastBatch::add_inserted(VertexId v, TetId t) {
  bits_[v / kGroup] |= std::uint64_t{1} << (v % kGroup);
  start_[v / kGroup] = t;
  ++inserted_;
}

void LastBatch::finish() {
  TetId running = before_all_;
  reserve_populated(free_before_, start_.size() + 1);
  free_before_.resize(start_.size() + 1);
  free_before_[0] = 0;
  for (std::size_t g = 0; g < start_.size(); ++g) {
    const TetId last_in_group = start_[g];
    start_[g] = running;
    if (last_in_group != kNoVertexTet) running = last_in_group;
    free_before_[g + 1] = free_before_[g] + static_cast<std::uint32_t>(kGroup - std::popcount(bits_[g]));
  }
}

VertexId LastBatch::nth(std::size_t k) const {
  // The group: the last one with fewer than k + 1 free vertices before it.
  const auto g = static_cast<std::size_t>(
      std::upper_bound(free_before_.begin(), free_before_.end(), static_cast<std::uint32_t>(k)) - free_before_.begin() - 1);
  std::size_t left = k - free_before_[g];
  for (std::size_t i = 0;; ++i)
    if (!(bits_[g] >> i & 1) && left-- == 0) return static_cast<VertexId>(g * kGroup + i);
}

std::optional<LastBatch> activate_next_cavity_batch(DelaunayState& s) {
  if (s.active_level == 1) return activate_last_level(s);
  activate_next_level(s, false);
  return std::nullopt;
}

LastBatch activate_last_level(DelaunayState& s) {
  LastBatch b;
  {
    const BigVector<TetId> vtet = tet_of_each_vertex(s);
    TetId first_known = kNoVertexTet;  // (every inserted vertex has a tet, in practice)
    for (VertexId v = 0; v < s.vertices() && first_known == kNoVertexTet; ++v)
      if (s.loc[v] == kInserted) first_known = vtet[v];
    b.reset(s.vertices(), first_known);
    for (VertexId v = 0; v < s.vertices(); ++v)
      if (s.loc[v] == kInserted) b.add_inserted(v, vtet[v]);
    b.finish();
  }
  BigVector<TetId>().swap(s.loc);
  BigVector<VertexId>().swap(s.pending);
  BigVector<std::uint8_t>().swap(s.level);
  s.active_level = 0;
  return b;
}

}  // namespace dt3
