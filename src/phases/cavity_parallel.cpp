// cavity_parallel.cpp - the cavity kernel: each batch goes in by Bowyer-Watson insertion, in
// parallel over ranges of vertex ids, then one by one for the points whose cavity crossed a
// range's border.
//
// Invariants: the mesh is the perturbed Delaunay triangulation of the inserted vertices at
// the start and end of every batch (so no flip and no repair is ever needed), and valid after
// every single insertion.
//
// Ranges are those of the local flipper (flip_local.cpp): the batch's points are in curve
// order, cut into one run per thread (run_shares), and thread k owns a tet when all its
// vertices lie in [lo_k, hi_k) (the infinite vertex counts as in every range). A thread
// inserts a point only if every tet in conflict with it is owned; it reads only owned tets
// and tets that share a facet with one (at least three vertices in its range; and, for a
// ghost tet whose hull plane holds the point, the real tet behind it, which has two), and
// it writes only owned tets, the new ones (all owned) and the back links of the cavity's
// outer neighbours. No tet has three vertices in two ranges, so no two threads touch a
// common tet. Conflicts never reach past an owned region unseen: the conflict region of a
// point is connected, so a thread that meets a conflicting tet it does not own stops there
// and leaves the point for a later pass, having written nothing. Inserting two points in
// disjoint owned regions at once is the same as inserting them one after the other, so each
// batch ends exactly Delaunay. The points left are tried again in slabs across the runs'
// borders (the same rules, with a slab of coordinates for a range of ids), then in slabs
// across the first slabs' borders, then one by one.
// The last batch's first pass runs in two steps with ranges of their own (two_step_pass);
// the argument holds for each, as no thread writes between them.
#include "phases/cavity_parallel.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <limits>
#include <optional>
#include <utility>

#include "phases/cavity_inserter.hpp"

namespace dt3 {

namespace {

using cavity::CavityInserter, cavity::Range, cavity::Slab, cavity::SlotBlock, cavity::take_slots, cavity::topped_up;
using cavity::joined_slots;
using cavity::kMargin, cavity::kNoStart, cavity::kNoTet;

// The points of run k that end two_step_pass()'s first step when one run has done them.
std::size_t probe_quota(const std::vector<std::size_t>& b, int k) {
  return std::max<std::size_t>(1, (b[k + 1] - b[k]) / 8);
}

// The points a pass left, in id order, each with a start (a tet near it, or kNoStart),
// held without a list of them: a list of the points with a start each was 8 bytes a point
// alive at the peak (1M Gaussian points: 68K points, 0.55 MB). Every batch but the last:
// the batch's pending list, with the start in loc (kInserted once a pass puts the point in).
// The last batch, which keeps no list or location per point (batches.hpp): the LastBatch's
// bits, and its groups' starts, which a run sets to its hint when it stops a point of a
// group that begins in its range (87% of the points stopped have the same start as the one
// before, and a start is only where a walk begins).
class LeftPoints {
 public:
  LeftPoints(DelaunayState& s, LastBatch* last) : s_(s), last_(last) {}
  std::size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }
  void add_count(std::size_t n) { n_ += n; }
  void sub_count(std::size_t n) { n_ -= n; }

  // Calls f(v) in id order for the batch's points that are left, and maybe some already in
  // (the pending list: all of them); is_left() tells which, for a thread's own points.
  template <class F>
  void candidates(F&& f) const {
    if (!last_) {
      for (VertexId v : s_.pending) f(v);
      return;
    }
    for (std::size_t g = 0; g < last_->groups(); ++g)
      for (std::uint64_t x = ~last_->word(g); x != 0; x &= x - 1)
        f(static_cast<VertexId>(g * LastBatch::kGroup + std::countr_zero(x)));
  }
  // Every batch but the last: the pending list cut down to the points left (the slab passes
  // scan it whole, each time; so does hand_over()).
  void drop_inserted() {
    std::size_t k = 0;
    for (VertexId v : s_.pending)
      if (s_.loc[v] != kInserted) s_.pending[k++] = v;
    if (k == 0) BigVector<VertexId>().swap(s_.pending);
    else s_.pending.resize(k);
  }
  bool is_left(VertexId v) const { return last_ ? !last_->inserted(v) : s_.loc[v] != kInserted; }
  void put_in(VertexId v) {
    if (last_) last_->put_in(v);
    else s_.loc[v] = kInserted;
  }
  TetId start(VertexId v) const { return last_ ? last_->start_of(v) : s_.loc[v]; }
  // In the first pass: v was stopped, t is its run's hint; groups beginning at `lo` or later
  // are the run's (the one it enters with is the run before's).
  void stop(VertexId v, TetId t, VertexId lo) {
    if (!last_) s_.loc[v] = t;
    else if (v / LastBatch::kGroup * LastBatch::kGroup >= lo) last_->group_start(v / LastBatch::kGroup) = t;
  }

  // For the slab pass, before any thread writes: thread k checks its own point v's start.
  // The last batch notes, per group, the slab that owns the group's start (at most one does;
  // only that one writes it).
  template <class Inserter>
  void check_start(VertexId v, const Inserter& in, std::uint16_t k) {
    if (!last_) s_.loc[v] = in.owned_start(s_.loc[v]);
    else if (in.owned_start(last_->start_of(v)) != kNoStart) owner_[v / LastBatch::kGroup] = k;
  }
  void reset_owners() {
    if (last_) owner_.assign(last_->groups(), kNoOwner);
  }
  // After the checks: the start for slab k's point v, owned by k, or kNoTet.
  TetId slab_start(VertexId v, std::uint16_t k) const {
    if (!last_) return s_.loc[v] == kNoStart ? kNoTet : s_.loc[v];
    return owner_[v / LastBatch::kGroup] == k ? last_->start_of(v) : kNoTet;
  }

  // The points left to insert_remaining(): in pending, each with its start in loc (created
  // again if the last batch freed it).
  void hand_over() {
    if (!last_) return drop_inserted();
    BigVector<VertexId> list;
    list.reserve(n_);
    candidates([&](VertexId v) { list.push_back(v); });
    if (!list.empty() && s_.loc.empty()) s_.loc.assign(s_.vertices(), kInserted);
    for (VertexId v : list) s_.loc[v] = start(v);
    s_.pending.swap(list);
  }

 private:
  static constexpr std::uint16_t kNoOwner = 0xFFFF;
  DelaunayState& s_;
  LastBatch* last_;
  std::size_t n_ = 0;
  std::vector<std::uint16_t> owner_;  // per group of the last batch, in the slab pass
};

// The slabs' unused blocks, for the serial pass to take in turn (listing them, then taking
// a copy of the list, was 0.2 MB of the peak of 1M Gaussian points: 31K slots, most of them
// for the serial pass's 3.8K points); `lists` holds their listed parts.
struct SpareSlots {
  std::vector<std::vector<TetId>> lists;
  std::vector<SlotBlock> blocks;
  std::size_t next = 0;
  // Lists the blocks not taken, as dead slots for later.
  void release_rest(std::vector<TetId>& out) {
    for (; next < blocks.size(); ++next) {
      reserve_more(out, blocks[next].size());
      blocks[next].list_into(out);
    }
  }
};

// The second pass: the points a run's border stopped lie along that border. Slabs across
// it (cut at quantiles of the points' coordinate along their widest axis) insert most of them
// in parallel; only those near where a slab border crosses a run border are left.
// Slab k's slots are blocks[k], what run k left of its block (the slots of its stopped
// points, roughly; for a second slab pass, what slab k of the first left), so they need no
// list (a list of them and its copy for the slabs were 3 MB of the peak at 1M points), topped
// up where the run used more per point than the batch's rate (without, a sphere shell's
// serial pass took 5742 points instead of 2039). A slab that runs short leaves its last
// points to the serial pass.
void slab_pass(DelaunayState& s, const std::vector<SlotBlock>& blocks, LeftPoints& left, SpareSlots& spare,
               CavityBatchStats& out) {
  const int parts = static_cast<int>(blocks.size());
  const std::size_t m = left.size();
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) lo[a] = std::numeric_limits<double>::infinity(), hi[a] = -lo[a];
  left.candidates([&](VertexId v) {
    if (!left.is_left(v)) return;
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], s.point(v)[a]), hi[a] = std::max(hi[a], s.point(v)[a]);
  });
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
  // The cuts at quantiles of a sample (a list of all the points' coordinates and one of each
  // slab's points were 0.7 MB at the peak of 1M points; the slabs need only be about even).
  std::vector<double> cut(parts + 1);
  {
    const std::size_t samples = std::min<std::size_t>(m, 4096);
    std::vector<double> x;
    x.reserve(samples);
    std::size_t j = 0;
    left.candidates([&](VertexId v) {
      if (!left.is_left(v)) return;
      if (x.size() < samples && j == x.size() * m / samples) x.push_back(s.point(v)[axis]);
      ++j;
    });
    cut[0] = -std::numeric_limits<double>::infinity(), cut[parts] = std::numeric_limits<double>::infinity();
    for (int k = 1; k < parts; ++k) {
      const std::size_t i = x.size() * k / parts;
      std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(i), x.end());
      cut[k] = x[i];
    }
  }
  auto slab_of = [&](VertexId v) {
    return static_cast<int>(std::upper_bound(cut.begin() + 1, cut.end() - 1, s.point(v)[axis]) - cut.begin() - 1);
  };
  std::vector<std::size_t> count(parts, 0);
  left.candidates([&](VertexId v) {
    if (left.is_left(v)) ++count[slab_of(v)];
  });
  std::vector<CavityInserter<Slab>> ins;
  std::vector<std::vector<TetId>> lists(parts);
  ins.reserve(parts);
  for (int k = 0; k < parts; ++k) {
    const auto need = static_cast<std::size_t>(s.cavity_rate * double(count[k])) + kMargin;
    ins.emplace_back(s, Slab{s.pts.data(), axis, cut[k], cut[k + 1]}, topped_up(s, blocks[k], need, lists[k]));
  }
  // The start tets are checked before any thread writes, as in the first pass. Each slab's
  // thread goes through all the points for its own (the slab first: whether another slab's
  // point is left is that slab's to read and write).
  left.reset_owners();
  parallel_tasks(s.rt, parts, [&](int k) {
    left.candidates([&](VertexId v) {
      if (slab_of(v) == k && left.is_left(v)) left.check_start(v, ins[k], static_cast<std::uint16_t>(k));
    });
  });
  std::vector<std::size_t> done(parts, 0);
  parallel_tasks(s.rt, parts, [&](int k) {
    left.candidates([&](VertexId v) {
      if (slab_of(v) != k || !left.is_left(v)) return;
      if (ins[k].insert(v, left.slab_start(v, static_cast<std::uint16_t>(k)))) left.put_in(v), ++done[k];
    });
  });
  for (const auto& in : ins) {
    in.release_freed(s.free_slots);
    spare.blocks.push_back(in.unused_block());
    out.sorted += in.sorted;
  }
  spare.lists = std::move(lists);  // the blocks' listed parts stay where they are
  for (std::size_t d : done) left.sub_count(d);
}

// The points the first pass stopped, in slabs across the runs' borders (slab_pass), which
// take over the runs' slots; what the slabs leave goes to `spare` for the serial pass.
void slab_passes(DelaunayState& s, const std::vector<CavityInserter<Range>>& ins, bool last, LeftPoints& left,
                 SpareSlots& spare, CavityBatchStats& out) {
  const int parts = static_cast<int>(ins.size());
  if (parts < 2 || parts >= 0xFFFF || left.size() < 64 * std::size_t(parts)) {  // (slab ids are 16 bits)
    for (const auto& in : ins) in.release(s.free_slots);
    return;
  }
  out.slab = left.size();
  if (!last) left.drop_inserted();
  std::vector<SlotBlock> blocks;
  for (const auto& in : ins) in.release_freed(s.free_slots), blocks.push_back(in.unused_block());
  slab_pass(s, blocks, left, spare, out);
  // The points it left lie where a slab border crosses a run border, along a line: a second
  // slab pass across that line (the widest axis of what is left) takes most of them in
  // parallel, on the first's unused blocks (whose lists must live through it). 1M points, 2
  // threads, points left to the serial passes (one run each): uniform 4728 -> 311, Gaussian
  // 10104 -> 754, ball 8077 -> 1094, grid 5046 -> 1098, sphere 2571 -> 671; slab and serial
  // passes, uniform (trace builds): the last batch's 0.117 -> 0.105 s (means of 5 runs), the
  // first and second batches' 9.5, 32.9 -> 8.0, 25.6 ms (means of 6). A batch but the last
  // drops its inserted points from the pending list first, as the passes scan it (without,
  // the second pass cost the second batch 10 ms where its serial pass had taken 5).
  if (left.size() >= 64 * std::size_t(parts)) {
    out.slab_again = left.size();
    SpareSlots before = std::move(spare);
    spare = SpareSlots{};
    slab_pass(s, before.blocks, left, spare, out);
  }
}

// The last pass: the points left go in one by one, one range holding everything, from their
// starts (walks never leave the range now, so only slots can end it). With one run these are
// the points its slots did not cover: insert_remaining() would take them too, but its
// per-tet marks cost 4 bytes per tet (sphere shell, 1M points, 1 thread: 508 points, peak
// 339 -> 286 MB). The slots: the slabs' unused blocks in turn, then, for the points they did
// not cover, slots at the batch's rate and a small margin, a round at a time. Slots taken
// and not used stay dead, faulted in (7 per point and a margin of 4096 came to about 5,000
// more than 1M uniform points' serial pass used).
void serial_pass(DelaunayState& s, TetId hint, LeftPoints& left, SpareSlots& spare, CavityBatchStats& out) {
  constexpr std::size_t kSerialMargin = 256;
  std::vector<TetId> given;
  for (std::size_t before = left.size() + 1; !left.empty() && left.size() < before;) {
    before = left.size();
    std::size_t done = 0;
    bool fresh = false;  // whether this round took slots beyond the slabs' blocks
    auto next_slots = [&] {
      if (spare.next < spare.blocks.size()) return spare.blocks[spare.next++];
      fresh = true;
      const auto need = static_cast<std::size_t>(s.cavity_rate * double(left.size() - done)) + kSerialMargin;
      return take_slots(s, need, given);
    };
    std::optional<CavityInserter<Range>> all(std::in_place, s, Range{0, 0xFFFFFFF0u}, next_slots());
    left.candidates([&](VertexId v) {
      if (!left.is_left(v)) return;
      const TetId t = left.start(v);
      const TetId st = t < s.mesh.size() && !s.mesh.is_dead(t) ? t : kNoTet;
      if (all->hint == kNoTet && st == kNoTet) all->hint = hint;
      while (!all->insert(v, st)) {  // out of slots: the next block, or the next round
        if (fresh) return;
        const TetId h = all->hint;
        all->release(s.free_slots);
        out.sorted += all->sorted;
        all.emplace(s, Range{0, 0xFFFFFFF0u}, next_slots());
        all->hint = h;
      }
      left.put_in(v), ++done;
    });
    all->release(s.free_slots);
    out.sorted += all->sorted;
    if (all->hint != kNoTet) hint = all->hint;
    left.sub_count(done);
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
    // The checked starts go to checked_, not over the groups' own: the two steps of the
    // last batch's pass (two_step_pass) check them against two sets of ranges.
    entry_.resize(parts);
    checked_.resize(last_->groups());
    for (int k = 0; k < parts; ++k) entry_[k] = last_->start_of(lo(ins[k]));
    parallel_tasks(s_.rt, parts, [&](int k) {
      entry_[k] = ins[k].owned_start(entry_[k]);
      for (std::size_t g = first_group(ins[k]); g < last_->groups() && g * LastBatch::kGroup < hi(ins[k]); ++g)
        checked_[g] = ins[k].owned_start(last_->group_start(g));
    });
  }

  template <class F>
  void visit(int k, const CavityInserter<Range>& in, const std::vector<std::size_t>& b, F&& f) {
    if (!last_) {
      for (std::size_t i = b[k]; i < b[k + 1]; ++i) f(s_.pending[i], s_.loc[s_.pending[i]]);
      return;
    }
    std::size_t n = 0;
    visit_ids(k, in, lo(in), hi(in), f, [] { return true; }, n);
  }

  // The last batch: f(v, start) for its points left with ids in [from, to) of run k's range,
  // in order, while go() holds (asked every 64 points); the id it stopped at (`to` at the
  // end), with the count of points visited in n.
  template <class F, class Go>
  VertexId visit_ids(int k, const CavityInserter<Range>& in, VertexId from, VertexId to, F&& f, Go&& go,
                     std::size_t& n) {
    const std::size_t g0 = from / LastBatch::kGroup;
    TetId start = g0 * LastBatch::kGroup >= lo(in) ? checked_[g0] : entry_[k];
    n = 0;
    for (VertexId v = from; v < to; ++v) {
      if (v % LastBatch::kGroup == 0 && v != from) start = checked_[v / LastBatch::kGroup];
      if (last_->inserted(v)) continue;
      if ((n & 63) == 63 && !go()) return v;
      f(v, start);
      ++n;
    }
    return to;
  }
  // The id of the batch's point i (i = size(): past the last vertex), before a pass.
  VertexId id_at(std::size_t i) const {
    return i < size() ? nth(i) : static_cast<VertexId>(s_.vertices());
  }
  // The last batch, between passes: the id of the c-th point left from id x on (c = 0: the
  // first at or after x), or past the last vertex. nth() would count by the groups' counts
  // of the batch's start, which a pass has changed.
  VertexId advance(VertexId x, std::size_t c) const {
    const std::size_t end = s_.vertices();
    std::size_t g = x / LastBatch::kGroup;
    std::uint64_t free = g < last_->groups() ? ~last_->word(g) & (~std::uint64_t{0} << (x % LastBatch::kGroup)) : 0;
    while (g < last_->groups()) {
      const auto here = static_cast<std::size_t>(std::popcount(free));
      if (c < here) {
        for (; c > 0; --c) free &= free - 1;
        return static_cast<VertexId>(std::min(end, g * LastBatch::kGroup + std::countr_zero(free)));
      }
      c -= here;
      if (++g < last_->groups()) free = ~last_->word(g);
    }
    return static_cast<VertexId>(end);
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
  std::vector<TetId> entry_, checked_;
};

// Inserts v from start t, or stops it (left for the slab pass, with the run's hint).
void insert_or_stop(CavityInserter<Range>& in, LeftPoints& left, VertexId v, TetId t, std::size_t& stopped) {
  if (in.insert(v, t == kNoStart ? kNoTet : t)) {
    left.put_in(v);
  } else {
    left.stop(v, in.hint == kNoTet ? kNoStart : in.hint, in.range().lo);
    ++stopped;
  }
}

// Step two's slots (two_step_pass): for run k, what its first step left of its block (the
// slots for the points of its quota it did not do, and for those it stopped, which the slab
// pass takes over with the rest of a run's leftover), then its part of the rest of `all`
// (from first_end on) for the batch's rate; the last run is topped up if that falls short,
// and what `all` has over is listed as dead. (Without the quota's share taken off, the last
// run's top-up came to 15-25K slots at 1M points, dead at the end.)
std::vector<SlotBlock> second_step_slots(DelaunayState& s, const std::vector<CavityInserter<Range>>& probe,
                                         const SlotBlock& all, std::size_t first_end,
                                         const std::vector<std::size_t>& b, const std::vector<std::size_t>& from,
                                         const std::vector<std::size_t>& to, const std::vector<std::size_t>& cut,
                                         std::vector<std::vector<TetId>>& lists, std::vector<TetId>& topped) {
  const int parts = static_cast<int>(probe.size());
  std::vector<SlotBlock> out;
  lists.assign(parts, {});
  std::size_t lo = first_end;
  for (int k = 0; k < parts; ++k) {
    const SlotBlock unused = probe[k].unused_block();
    const std::size_t rest = (from[k] - cut[k]) + (cut[k + 1] - to[k]);
    const std::size_t need = static_cast<std::size_t>(s.cavity_rate * double(rest)) + kMargin;
    const std::size_t quota = probe_quota(b, k), done = to[k] - from[k];
    const auto surplus = static_cast<std::size_t>(s.cavity_rate * double(quota > done ? quota - done : 0));
    const std::size_t kept = std::min(unused.size(), surplus);  // of `unused`, for step two's points
    SlotBlock part = all;
    part.lo = std::min(lo, all.hi);
    part.hi = std::min(all.hi, lo + need - std::min(need, kept));
    lo = part.hi;
    out.push_back(joined_slots(unused, part, lists[k]));
    if (k + 1 == parts) {
      SlotBlock over = all;  // (0-385 slots at 1M points, 0-138 short; five inputs, 2 runs each)
      over.lo = lo;
      reserve_more(s.free_slots, over.size());
      over.list_into(s.free_slots);
      const std::size_t want = need + unused.size() - kept;
      if (out.back().size() < want) out.back() = topped_up(s, out.back(), want, topped);
    }
  }
  return out;
}

// The last batch's first pass in two steps, for cores that do not run at one speed (see
// run_shares). Cut by the batch before's paces, the threads had often changed cores since:
// at 1M uniform points, while one core ran 1.33 times slower than the other, the faster idled
// for 0.24-0.42 s of the last batch's 1.1 s in 8 of 10 runs (59ebe55).
//
// Step one: each run inserts from the middle of its range (away from its borders) until one
// of them has done an 8th of its points; the others stop at their next check, so no core
// waits. Step two, on the same threads (parallel_two_steps): what is left is cut again by
// the paces just measured, and run k takes the points [cut_k, from_k) and [to_k, cut_k+1),
// in a range of ids of its own, so the runs still meet at one border each:
//
//   batch order:  0 ...... from_0 ... to_0 ...... cut_1 ...... from_1 ... to_1 ...... np
//   step one:              [ run 0 )                             [ run 1 )
//   step two:     [ run 0 )          [ run 0 ....)[ run 1 ......)         [ run 1 ...)
//
// The slots: `all` in order, step one's blocks first (up to first_end), then step two's,
// each after what its run's step one left. `probe` holds step one's inserters, then step
// two's (their listed slots in `lists`, the last's top-up in `topped`); b becomes the cuts.
void two_step_pass(DelaunayState& s, BatchPoints& points, std::vector<CavityInserter<Range>>& probe,
                   const SlotBlock& all, std::size_t first_end, std::vector<std::size_t>& b,
                   LeftPoints& left, std::vector<std::size_t>& stopped,
                   std::vector<std::vector<TetId>>& lists, std::vector<TetId>& topped) {
  const int parts = static_cast<int>(probe.size());
  std::vector<std::size_t> from(parts), to(parts);
  std::vector<VertexId> from_id(parts), end_id(parts), to_id(parts), cut_id(parts + 1, 0);
  for (int k = 0; k < parts; ++k) {  // before any thread writes: nth() reads the bits
    from[k] = (b[k] + b[k + 1]) / 2;
    from_id[k] = points.id_at(from[k]), end_id[k] = points.id_at(b[k + 1]);
  }
  std::vector<double> pace(parts, 0.0);
  std::vector<std::size_t> cut;
  std::vector<CavityInserter<Range>> ins;
  std::atomic<bool> enough{false};
  auto step_one = [&](int k) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t quota = probe_quota(b, k);
    std::size_t done = 0, n = 0;
    auto go = [&] {
      if (done >= quota) enough.store(true, std::memory_order_relaxed);
      return !enough.load(std::memory_order_relaxed);
    };
    to_id[k] = points.visit_ids(k, probe[k], from_id[k], end_id[k],
        [&](VertexId v, TetId t) { insert_or_stop(probe[k], left, v, t, stopped[k]), ++done; }, go, n);
    to[k] = from[k] + n;
    enough.store(true, std::memory_order_relaxed);  // done, or at the end of its range
    const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
    pace[k] = dt.count() / double(std::max<std::size_t>(1, n));
  };
  auto between = [&] {
    cut = balanced_cuts(from, to, relative_paces(pace), points.size());
    // cut_k+1 lies between to_k and from_k+1, where no point went in: counted from to_k's id
    for (int k = 0; k < parts; ++k) cut_id[k + 1] = points.advance(to_id[k], cut[k + 1] - to[k]);
    for (auto& in : probe) in.release_freed(s.free_slots);
    const std::vector<SlotBlock> slots = second_step_slots(s, probe, all, first_end, b, from, to, cut, lists, topped);
    ins.reserve(parts);
    for (int k = 0; k < parts; ++k)
      ins.emplace_back(s, Range{cut_id[k], k + 1 == parts ? 0xFFFFFFF0u : cut_id[k + 1]}, slots[k]);
    std::vector<CavityInserter<Range>>().swap(probe);  // (their buffers, not alive at the peak)
    points.check_starts(ins, cut);  // (inside this region: on this thread)
  };
  auto step_two = [&](int k) {
    auto put = [&](VertexId v, TetId t) { insert_or_stop(ins[k], left, v, t, stopped[k]); };
    auto always = [] { return true; };
    std::size_t n = 0;
    points.visit_ids(k, ins[k], cut_id[k], from_id[k], put, always, n);
    points.visit_ids(k, ins[k], to_id[k], cut_id[k + 1], put, always, n);
  };
  parallel_two_steps(s.rt, parts, step_one, between, step_two);
  b = cut;
  probe.swap(ins);
}

}  // namespace

CavityBatchStats insert_batch_by_cavity(DelaunayState& s, LastBatch* last, int max_runs) {
  BatchPoints points(s, last);
  const std::size_t np = points.size();
  if (np == 0) return {};
  const int runs = max_runs > 0 ? std::min(s.rt.threads, max_runs) : s.rt.threads;
  const int parts = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(runs), np / 256 + 1));
  const std::vector<double> share = run_shares(s, parts);
  std::vector<std::size_t> b(parts + 1);
  for (int k = 0; k <= parts; ++k) b[k] = std::min(np, static_cast<std::size_t>(double(np) * share[k]));
  if (s.vertex_mark.size() * 3 < s.pts.size()) {
    reserve_populated(s.vertex_mark, s.pts.size() / 3);
    s.vertex_mark.assign(s.pts.size() / 3, 0);
  }
  // Each run gets s.cavity_rate slots per point and a margin. Slots given and not used stay
  // dead, faulted in for nothing, so the rate is the last batch's (see the end); a run that
  // runs out leaves its last points to the slab pass, which costs little more.
  // (The two steps of the last batch: the first step's points only; the second's come after.)
  const bool two_steps = last && parts > 1 && np >= kTwoStepRun * std::size_t(parts);
  const std::size_t live_before = s.mesh.size() - s.free_slots.size();
  std::vector<std::size_t> first(parts + 1, 0);
  for (int k = 0; k < parts; ++k) {
    const std::size_t n = two_steps ? probe_quota(b, k) : b[k + 1] - b[k];
    first[k + 1] = first[k] + static_cast<std::size_t>(s.cavity_rate * double(n)) + kMargin;
  }
  // two steps: the second step's slots after the first's, for the rest of the points
  std::size_t total = first[parts];
  if (two_steps)
    for (int k = 0; k < parts; ++k)
      total += static_cast<std::size_t>(s.cavity_rate * double(b[k + 1] - b[k] - probe_quota(b, k))) + kMargin;
  std::vector<TetId> given;
  const SlotBlock all_slots = take_slots(s, total, given);
  std::vector<CavityInserter<Range>> ins;
  ins.reserve(parts);
  for (int k = 0; k < parts; ++k) {
    Range r{k == 0 ? 0 : points.nth(b[k]), k + 1 == parts ? 0xFFFFFFF0u : points.nth(b[k + 1])};
    SlotBlock part = all_slots;
    part.lo = first[k], part.hi = first[k + 1];
    ins.emplace_back(s, r, part);
  }
  // Each point starts from its start tet, kept only if its run owns it (owned_start); the
  // points a run stops are left, with a tet near them for the second pass.
  points.check_starts(ins, b);
  LeftPoints left(s, last);
  std::vector<std::size_t> stopped(parts, 0);
  // two steps: the second step's listed slots (and the last run's top-up), through the slab pass
  std::vector<std::vector<TetId>> lists;
  std::vector<TetId> topped;
  if (two_steps) {
    two_step_pass(s, points, ins, all_slots, first[parts], b, left, stopped, lists, topped);
  } else {
    std::vector<double> pace(parts, 0.0);
    parallel_tasks(s.rt, parts, [&](int k) {
      const auto t0 = std::chrono::steady_clock::now();
      points.visit(k, ins[k], b, [&](VertexId v, TetId t) { insert_or_stop(ins[k], left, v, t, stopped[k]); });
      const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
      pace[k] = dt.count() / double(std::max<std::size_t>(1, b[k + 1] - b[k]));
    });
    std::size_t fewest = np;
    for (int k = 0; k < parts; ++k) fewest = std::min(fewest, b[k + 1] - b[k]);
    next_run_pace(s, std::move(pace), fewest);
  }
  for (std::size_t n : stopped) left.add_count(n);
  CavityBatchStats out;
  for (const auto& in : ins) out.sorted += in.sorted;
  for (int k = 0; k < parts; ++k) out.run_points.push_back(b[k + 1] - b[k]);
  SpareSlots spare;
  slab_passes(s, ins, last != nullptr, left, spare, out);
  out.serial = left.size();
  if (!left.empty()) serial_pass(s, ins[0].hint, left, spare, out);
  spare.release_rest(s.free_slots);
  // What is left goes to insert_remaining() with its start in loc.
  left.hand_over();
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
