// cavity_parallel.cpp - the cavity kernel: each batch goes in by Bowyer-Watson insertion, in
// parallel over ranges of vertex ids, then one by one for the points whose cavity crossed a
// range's border.
//
// Invariants: the mesh is the perturbed Delaunay triangulation of the inserted vertices at
// the start and end of every batch (so no flip and no repair is ever needed), and valid after
// every single insertion.
//
// Ranges are those of the local flipper (flip_local.cpp): the batch's points are in curve
// order, cut into one run per thread, and thread k owns a tet when all its vertices lie in
// [lo_k, hi_k) (the infinite vertex counts as in every range). A thread inserts a point only
// if every tet in conflict with it is owned; it reads only owned tets and tets that share a
// facet with one (at least three vertices in its range; and, for a ghost tet whose hull
// plane holds the point, the real tet behind it, which has two), and it writes only owned
// tets, the new ones (all owned) and the back links of the cavity's outer neighbours. No tet
// has three vertices in two ranges, so no two threads touch a common tet. Conflicts never
// reach past an owned region unseen: the conflict region of a point is connected, so a
// thread that meets a conflicting tet it does not own stops there and leaves the point for
// a later pass, having written nothing. Inserting two points in disjoint owned regions at
// once is the same as inserting them one after the other, so each batch ends exactly
// Delaunay. The points left are tried again in slabs across the runs' borders (the same
// rules, with a slab of coordinates for a range of ids), then one by one.
#include "phases/cavity_parallel.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "phases/cavity_inserter.hpp"

namespace dt3 {

namespace {

using cavity::CavityInserter, cavity::Range, cavity::Slab, cavity::SlotBlock, cavity::take_slots, cavity::topped_up;
using cavity::kMargin, cavity::kNoStart, cavity::kNoTet;

// The points a pass left, in id order, each with a start: a tet near it (its run's last
// insertion when it was stopped) or kNoStart; kInserted once a later pass puts it in.
struct Stopped {
  BigVector<VertexId> v;
  BigVector<TetId> start;
  std::size_t size() const { return v.size(); }
  bool empty() const { return v.empty(); }
  void add(VertexId x, TetId t) { v.push_back(x), start.push_back(t); }
  // Room for n points in mappings of their own that stay below huge-page size (untouched
  // pages cost nothing): the lists then never grow by copying and never sit in malloc's heap,
  // where the steps of their growth left holes. They are alive at the peak, the end of the
  // last batch: 1M Gaussian points, with the single allocations of release() and topped_up(),
  // 251.11-251.16 -> 250.36-250.55 MB (3 runs each), the worker thread's malloc arena
  // 232 -> 24 kB resident.
  void reserve(std::size_t n) {
    constexpr std::size_t kMost = (kHugeMin - 4096) / sizeof(VertexId);
    const std::size_t k = std::clamp(n, kMapMin / sizeof(VertexId), kMost);
    v.reserve(k), start.reserve(k);
  }
  // Drops the points put in, marking them in loc (unless the last batch freed it).
  void keep_left(BigVector<TetId>& loc) {
    std::size_t k = 0;
    for (std::size_t j = 0; j < v.size(); ++j) {
      if (start[j] != kInserted) v[k] = v[j], start[k++] = start[j];
      else if (!loc.empty()) loc[v[j]] = kInserted;
    }
    v.resize(k), start.resize(k);
  }
};

// The second pass: the points a run's border stopped lie along that border. Slabs across
// it (cut at quantiles of the points' coordinate along their widest axis) insert most of them
// in parallel; only those near where a slab border crosses a run border are left in rest.
// Slab k's slots are what run k left of its block (the slots of its stopped points, roughly),
// so they need no list (a list of them and its copy for the slabs were 3 MB of the peak at
// 1M points), topped up where the run used more per point than the batch's rate (without,
// a sphere shell's serial pass took 5742 points instead of 2039). A slab that runs short
// leaves its last points to the serial pass.
void slab_pass(DelaunayState& s, const std::vector<CavityInserter<Range>>& runs, Stopped& rest,
               CavityBatchStats& out) {
  const int parts = static_cast<int>(runs.size());
  const std::size_t m = rest.size();
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) lo[a] = hi[a] = s.point(rest.v[0])[a];
  for (VertexId v : rest.v)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], s.point(v)[a]), hi[a] = std::max(hi[a], s.point(v)[a]);
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
  // The cuts at quantiles of a sample (a list of all the points' coordinates and one of each
  // slab's points were 0.7 MB at the peak of 1M points; the slabs need only be about even).
  std::vector<double> cut(parts + 1);
  {
    const std::size_t samples = std::min<std::size_t>(m, 4096);
    std::vector<double> x(samples);
    for (std::size_t i = 0; i < samples; ++i) x[i] = s.point(rest.v[i * m / samples])[axis];
    cut[0] = -std::numeric_limits<double>::infinity(), cut[parts] = std::numeric_limits<double>::infinity();
    for (int k = 1; k < parts; ++k) {
      std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(samples * k / parts), x.end());
      cut[k] = x[samples * k / parts];
    }
  }
  auto slab_of = [&](std::size_t j) {
    return static_cast<int>(std::upper_bound(cut.begin() + 1, cut.end() - 1, s.point(rest.v[j])[axis]) - cut.begin() - 1);
  };
  std::vector<std::size_t> count(parts, 0);
  for (std::size_t j = 0; j < m; ++j) ++count[slab_of(j)];
  std::vector<CavityInserter<Slab>> ins;
  std::vector<std::vector<TetId>> lists(parts);
  ins.reserve(parts);
  for (int k = 0; k < parts; ++k) {
    runs[k].release_freed(s.free_slots);
    const auto need = static_cast<std::size_t>(s.cavity_rate * double(count[k])) + kMargin;
    ins.emplace_back(s, Slab{s.pts.data(), axis, cut[k], cut[k + 1]}, topped_up(s, runs[k].unused_block(), need, lists[k]));
  }
  // The start tets are checked before any thread writes, as in the first pass.
  // Each slab's thread goes through all the points for its own.
  parallel_tasks(s.rt, parts, [&](int k) {
    for (std::size_t j = 0; j < m; ++j)
      if (slab_of(j) == k) rest.start[j] = ins[k].owned_start(rest.start[j]);
  });
  parallel_tasks(s.rt, parts, [&](int k) {
    for (std::size_t j = 0; j < m; ++j) {
      if (slab_of(j) != k) continue;
      TetId& t = rest.start[j];
      if (ins[k].insert(rest.v[j], t == kNoStart ? kNoTet : t)) t = kInserted;
    }
  });
  for (const auto& in : ins) in.release(s.free_slots), out.sorted += in.sorted;
  rest.keep_left(s.loc);
}

// The last pass: the points left go in one by one, one range holding everything, from the
// last insertion of their own run (walks never leave the range now, so only slots can end
// it). With one run these are the points its slots did not cover: insert_remaining() would
// take them too, but its per-tet marks cost 4 bytes per tet (sphere shell, 1M points,
// 1 thread: 508 points, peak 339 -> 286 MB). Slots at the batch's rate and a small margin,
// again for the points a round's slots did not cover: slots taken and not used stay dead,
// faulted in (7 per point and a margin of 4096 came to about 5,000 more than 1M uniform
// points' serial pass used).
void serial_pass(DelaunayState& s, TetId hint, Stopped& rest, CavityBatchStats& out) {
  constexpr std::size_t kSerialMargin = 256;
  for (std::size_t before = rest.size() + 1; !rest.empty() && rest.size() < before;) {
    before = rest.size();
    std::vector<TetId> given;
    const auto need = static_cast<std::size_t>(s.cavity_rate * double(rest.size())) + kSerialMargin;
    CavityInserter<Range> all(s, Range{0, 0xFFFFFFF0u}, take_slots(s, need, given));
    for (std::size_t i = 0; i < rest.size(); ++i) {
      const TetId t = rest.start[i];
      const TetId st = t < s.mesh.size() && !s.mesh.is_dead(t) ? t : kNoTet;
      if (all.hint == kNoTet && st == kNoTet) all.hint = hint;
      if (all.insert(rest.v[i], st)) rest.start[i] = kInserted;
    }
    all.release(s.free_slots);
    out.sorted += all.sorted;
    if (all.hint != kNoTet) hint = all.hint;
    rest.keep_left(s.loc);
  }
}

// A batch's points for the first pass, from the pending list and loc (every batch but the
// last), or from a LastBatch. Each run k visits its own in id order through visit(k, f),
// which calls f(v, start) (start: kNoStart or a tet the run owned before any thread wrote).
class BatchPoints {
 public:
  BatchPoints(DelaunayState& s, LastBatch* last) : s_(s), last_(last) {}
  std::size_t size() const { return last_ ? last_->size() : s_.pending.size(); }
  VertexId nth(std::size_t k) const { return last_ ? last_->nth(k) : s_.pending[k]; }

  // Checks the start tets against the runs' ranges, before any thread writes.
  void check_starts(const std::vector<CavityInserter<Range>>& ins, const std::vector<std::size_t>& b) {
    const int parts = static_cast<int>(ins.size());
    if (!last_) {
      parallel_tasks(s_.rt, parts, [&](int k) {
        for (std::size_t i = b[k]; i < b[k + 1]; ++i) s_.loc[s_.pending[i]] = ins[k].owned_start(s_.loc[s_.pending[i]]);
      });
      return;
    }
    // The last batch: run k checks the starts of the groups that begin in its range, and
    // the one it enters with (read first: it may be the run before's to check).
    entry_.resize(parts);
    for (int k = 0; k < parts; ++k) entry_[k] = last_->start_of(lo(ins[k]));
    parallel_tasks(s_.rt, parts, [&](int k) {
      entry_[k] = ins[k].owned_start(entry_[k]);
      for (std::size_t g = first_group(ins[k]); g < last_->groups() && g * LastBatch::kGroup < hi(ins[k]); ++g)
        last_->group_start(g) = ins[k].owned_start(last_->group_start(g));
    });
  }

  template <class F>
  void visit(int k, const CavityInserter<Range>& in, const std::vector<std::size_t>& b, F&& f) {
    if (!last_) {
      for (std::size_t i = b[k]; i < b[k + 1]; ++i) f(s_.pending[i], s_.loc[s_.pending[i]]);
      return;
    }
    TetId start = entry_[k];
    const VertexId begin = lo(in), end = hi(in);
    for (VertexId v = begin; v < end; ++v) {
      if (v % LastBatch::kGroup == 0 && v != begin) start = last_->start_of(v);
      if (!last_->inserted(v)) f(v, start);
    }
  }

 private:
  VertexId lo(const CavityInserter<Range>& in) const { return in.range().lo; }
  VertexId hi(const CavityInserter<Range>& in) const {
    return static_cast<VertexId>(std::min<std::size_t>(in.range().hi, s_.vertices()));
  }
  std::size_t first_group(const CavityInserter<Range>& in) const {  // the first that begins in it
    return (std::size_t{lo(in)} + LastBatch::kGroup - 1) / LastBatch::kGroup;
  }

  DelaunayState& s_;
  LastBatch* last_;
  std::vector<TetId> entry_;
};

}  // namespace

CavityBatchStats insert_batch_by_cavity(DelaunayState& s, LastBatch* last) {
  BatchPoints points(s, last);
  const std::size_t np = points.size();
  if (np == 0) return {};
  const int parts = static_cast<int>(std::min<std::size_t>(s.rt.threads, np / 256 + 1));
  std::vector<std::size_t> b(parts + 1);
  for (int k = 0; k <= parts; ++k) b[k] = np * k / parts;
  if (s.vertex_mark.size() * 3 < s.pts.size()) s.vertex_mark.assign(s.pts.size() / 3, 0);
  // Each run gets s.cavity_rate slots per point and a margin. Slots given and not used stay
  // dead, faulted in for nothing, so the rate is the last batch's (see the end); a run that
  // runs out leaves its last points to the slab pass, which costs little more.
  const std::size_t live_before = s.mesh.size() - s.free_slots.size();
  std::vector<std::size_t> first(parts + 1, 0);
  for (int k = 0; k < parts; ++k)
    first[k + 1] = first[k] + static_cast<std::size_t>(s.cavity_rate * double(b[k + 1] - b[k])) + kMargin;
  std::vector<TetId> given;
  const SlotBlock all_slots = take_slots(s, first[parts], given);
  std::vector<CavityInserter<Range>> ins;
  ins.reserve(parts);
  for (int k = 0; k < parts; ++k) {
    Range r{k == 0 ? 0 : points.nth(b[k]), k + 1 == parts ? 0xFFFFFFF0u : points.nth(b[k + 1])};
    SlotBlock part = all_slots;
    part.lo = first[k], part.hi = first[k + 1];
    ins.emplace_back(s, r, part);
  }
  // Each point starts from its start tet, kept only if its run owns it (owned_start); the
  // points a run stops are kept, in id order, with a tet near them for the second pass.
  points.check_starts(ins, b);
  std::vector<Stopped> stopped(parts);
  stopped[0].reserve(np);  // the others are appended to it
  for (int k = 1; k < parts; ++k) stopped[k].reserve(b[k + 1] - b[k]);
  parallel_tasks(s.rt, parts, [&](int k) {
    points.visit(k, ins[k], b, [&](VertexId v, TetId t) {
      if (ins[k].insert(v, t == kNoStart ? kNoTet : t)) {
        if (!last) s.loc[v] = kInserted;
      } else {
        stopped[k].add(v, ins[k].hint == kNoTet ? kNoStart : ins[k].hint);
      }
    });
  });
  Stopped rest = std::move(stopped[0]);
  for (int k = 1; k < parts; ++k) {
    rest.v.insert(rest.v.end(), stopped[k].v.begin(), stopped[k].v.end());
    rest.start.insert(rest.start.end(), stopped[k].start.begin(), stopped[k].start.end());
    stopped[k] = Stopped();
  }
  // Freed now: the mesh is at its largest from here on.
  BigVector<VertexId>().swap(s.pending);
  CavityBatchStats out;
  for (const auto& in : ins) out.sorted += in.sorted;
  if (parts > 1 && rest.size() >= 64 * std::size_t(parts)) {
    out.slab = rest.size();
    slab_pass(s, ins, rest, out);  // it releases the runs' slots
  } else {
    for (const auto& in : ins) in.release(s.free_slots);
  }
  out.serial = rest.size();
  if (!rest.empty()) serial_pass(s, ins[0].hint, rest, out);
  // What is left goes to insert_remaining() with its start in loc (recreated if the last
  // batch freed it).
  if (!rest.empty() && s.loc.empty()) s.loc.assign(s.vertices(), kInserted);
  for (std::size_t i = 0; i < rest.size(); ++i) s.loc[rest.v[i]] = rest.start[i];
  s.pending.swap(rest.v);
  insert_remaining(s);  // whatever the slots did not cover (none, in practice)
  // The net tets per point of this batch, for the next one's slots, with a little over: the
  // rate changes little from batch to batch (measured at 1M points, the three parallel
  // batches: uniform 6.79, 6.74, 6.75; sphere shell 6.70, 6.66, 6.71), and the margin of
  // each run covers a small shortfall. With 7 for every batch, 225K slots were left dead at
  // the end of 1M uniform points; 1.005 x the rate + 0.01 left about 40K, and the peak at
  // 10M points fell by 11 MB with + 0.005 alone (the slab and serial counts hardly moved).
  const std::size_t live_after = s.mesh.size() - s.free_slots.size();
  s.cavity_rate = std::clamp(double(live_after - live_before) / double(np) + 0.005, 1.0, 7.0);
  return out;
}

}  // namespace dt3
