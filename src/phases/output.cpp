// output.cpp - see output.hpp.
//
// Invariant used by the in-place move: real tet t gets output number o(t) <= t (numbers follow
// slot order, skipping ghosts and dead slots), and its four neighbour words go to positions
// 4 o .. 4 o + 3 of the buffer, which lie below t's own record (8 t .. 8 t + 7). Moving the
// tets in increasing slot order therefore only ever overwrites records already moved, and
// the words between 4 o and 8 t are spent. Threads move chunks of slots taken in order; a
// chunk's packed words may land on an earlier chunk's records (about half-way down: o(t) is
// nearly t, and 4 o nearly 8 (t / 2)), so it waits until every such chunk is done.
#include "phases/output.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <mutex>
#include <thread>

#include "mesh/tet_order.hpp"
#include "parallel/memory.hpp"

namespace dt3 {

namespace {

template <class V>
void free_vector(V& v) {
  V().swap(v);
}

void release_scratch(DelaunayState& s) {
  free_vector(s.vote), free_vector(s.owner), free_vector(s.scan);
  free_vector(s.flip_epoch), free_vector(s.vertex_mark), free_vector(s.loc), free_vector(s.nonstrict);
  free_vector(s.pending), free_vector(s.level), free_vector(s.suspects);
  free_vector(s.pts);  // the output needs only the ids
  free_vector(s.free_slots);
  s.flip_work.reset();
}

// Gives the pages past the first `used` elements back to the kernel; the vector keeps its
// capacity (the pages read as zero if it ever grows into them).
void release_tail(std::vector<std::int32_t>& v, std::size_t used) {
  const std::uintptr_t page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto b = reinterpret_cast<std::uintptr_t>(v.data() + used);
  const auto e = reinterpret_cast<std::uintptr_t>(v.data() + v.capacity());
  const std::uintptr_t lo = (b + page - 1) & ~(page - 1), hi = e & ~(page - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_DONTNEED);
}

// Output numbers as ranks in slot order, from a bitmap of the real tets and a count per 64
// slots: a number costs two reads and a bit count. Pass 2 counts once per link, and x86-64's
// baseline has no popcnt instruction (GCC makes __builtin_popcountll a call into libgcc, 1.2%
// of a 1M-point run; counted inline by shifts and masks, pass 2 took 60 ms with 2 threads),
// so there it is compiled a second time for CPUs that have one (every x86-64 CPU since
// 2008-9; 26 ms), picked at run time.
struct Numbering {
  const std::uint64_t* bits;
  const std::uint32_t* before;

  bool real(TetId t) const { return bits[t >> 6] >> (t & 63) & 1; }
  template <bool kPopcnt>
  static std::uint32_t bits_set(std::uint64_t x) {
    if constexpr (kPopcnt) {
      return static_cast<std::uint32_t>(__builtin_popcountll(x));
    } else {
      x -= (x >> 1) & 0x5555555555555555ull;
      x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
      x = (x + (x >> 4)) & 0x0F0F0F0F0F0F0F0Full;
      return static_cast<std::uint32_t>((x * 0x0101010101010101ull) >> 56);
    }
  }
  template <bool kPopcnt>
  FacetRef of(TetId t) const {  // kNoTet (-1 as int32) for ghosts
    const std::uint64_t b = bits[t >> 6], below = b & ((std::uint64_t{1} << (t & 63)) - 1);
    return (b >> (t & 63) & 1) ? before[t >> 6] + bits_set<kPopcnt>(below) : kNoTet;
  }
};

// Slots [t0, t1), whose tets get output numbers from o on: the vertices to out as input
// indices, the links as output neighbour numbers packed down to words 4 o .. (all eight
// words read first: for the first tets the packed words are the record's own).
template <bool kPopcnt>
[[gnu::always_inline]] inline void move_chunk(std::int32_t* w, std::uint32_t* out, const std::uint32_t* orig,
                                              const Numbering& num, std::size_t t0, std::size_t t1, std::size_t o) {
  for (std::size_t t = t0; t < t1; ++t) {
    if (!num.real(static_cast<TetId>(t))) continue;
    std::int32_t r[8];
    for (int k = 0; k < 8; ++k) r[k] = w[8 * t + k];
    for (int k = 0; k < 4; ++k) out[4 * o + k] = orig[static_cast<VertexId>(r[k])];
    for (int k = 0; k < 4; ++k)
      w[4 * o + k] = static_cast<std::int32_t>(num.of<kPopcnt>(ref_tet(static_cast<FacetRef>(r[4 + k]))));
    ++o;
  }
}

#if (defined(__x86_64__) || defined(__i386__)) && defined(__GNUC__) && !defined(__POPCNT__)
#define DT3_POPCNT_TARGET __attribute__((target("popcnt")))
bool have_popcnt() { return __builtin_cpu_supports("popcnt"); }
#else
#define DT3_POPCNT_TARGET
bool have_popcnt() { return true; }  // the target has it, or the builtin is the best count there
#endif

DT3_POPCNT_TARGET void move_chunk_popcnt(std::int32_t* w, std::uint32_t* out, const std::uint32_t* orig,
                                         const Numbering& num, std::size_t t0, std::size_t t1, std::size_t o) {
  move_chunk<true>(w, out, orig, num, t0, t1, o);
}

// The input index of each vertex (orig unpacked), in tri.vertex_map's storage: its pages are
// faulted in here once and serve twice, as the lookup of pass 3 and then as the map (fresh
// pages for the lookup alone cost 0.015 s at 1M points; the packed list read directly, 0.04 s).
// Allocated after the points are freed, so that it adds nothing to the peak.
const std::uint32_t* unpack_orig(DelaunayState& s, Triangulation& tri) {
  reserve_populated(tri.vertex_map, s.inputs);
  tri.vertex_map.resize(s.inputs);
  std::uint32_t* map = tri.vertex_map.data();
  const std::size_t nv = s.orig.size();
  parallel_blocks(s.rt, (nv + 4095) / 4096, [&](std::size_t c) {
    for (std::size_t i = 4096 * c; i < std::min(nv, 4096 * c + 4096); ++i) map[i] = s.orig[i];
  });
  free_vector(s.orig);
  return map;
}

// Built last, over the lookup: every input point keeps itself but the merged ones.
void write_vertex_map(DelaunayState& s, Triangulation& tri) {
  std::uint32_t* map = tri.vertex_map.data();
  parallel_blocks(s.rt, (s.inputs + 4095) / 4096, [&](std::size_t c) {
    for (std::size_t i = 4096 * c; i < std::min(s.inputs, 4096 * c + 4096); ++i)
      map[i] = static_cast<std::uint32_t>(i);
  });
  for (const auto& [input, kept] : s.merged) map[input] = kept;
  free_vector(s.merged);
}

// Pass 2 of write_output() over chunks of slots (2 MiB of records), which every thread takes
// in slot order. tri.tets grows a chunk at a time (so its pages are touched only as it
// fills), and the records spent, above every packed word taken and below every record not
// yet read, go back to the kernel as it goes: the output replaces the mesh page for page
// instead of adding tri.tets to it (1M points: peak 408 -> 357 MB). Pages go back whole
// (the records sit on huge pages, and cutting one up costs a split: 0.41 s for the pass in
// 4 KiB steps, 0.05 s in 2 MiB). The links were renumbered in a pass of their own before
// (0.021 s at 1M uniform points, 2 threads) and the chunks moved on one thread (0.053 s);
// together on 2 threads, 0.053-0.057 s (the output phase 0.084 -> 0.073 s, medians of 8
// interleaved runs).
void move_records(const Runtime& rt, std::vector<std::int32_t>& words, std::vector<std::uint32_t>& tets,
                  const std::uint32_t* orig, const Numbering& num, std::size_t slots) {
  constexpr std::size_t kChunk = std::size_t{1} << 16;
  constexpr std::uintptr_t kPage = std::uintptr_t{2} << 20;
  const std::size_t chunks = (slots + kChunk - 1) / kChunk;
  auto first_out = [&](std::size_t c) {  // the output number of chunk c's first tet
    return std::size_t{num.before[(std::min(slots, c * kChunk) + 63) / 64]};
  };
  const bool popcnt = have_popcnt();
  std::int32_t* const w = words.data();
  std::uint32_t* const out = tets.data();  // (reserved: it never moves)
  std::mutex mu;  // over taken, done, prefix's stores, tets' size and the releases
  std::size_t taken = 0;
  std::vector<char> done(chunks, 0);
  std::atomic<std::size_t> prefix{0};  // chunks [0, prefix) are done
  std::atomic<std::size_t> sized{0};   // tets holds chunks [0, sized)
  parallel_tasks(rt, rt.threads, [&](int) {
    for (;;) {
      std::size_t c;
      {
        std::lock_guard<std::mutex> lock(mu);
        if (taken == chunks) return;
        c = taken++;
      }
      const std::size_t o = first_out(c), o_end = first_out(c + 1);
      // tets grows in chunk order, each chunk's pages faulted in first on its own thread
      // (faulted by the resize, in turn, the pass took 0.066-0.072 s)
      populate_pages(out + 4 * o, 4 * (o_end - o) * sizeof(std::uint32_t));
      while (sized.load(std::memory_order_acquire) != c) std::this_thread::yield();
      tets.resize(4 * o_end);
      sized.store(c + 1, std::memory_order_release);
      // The chunks whose records words [4 o, 4 o_end) overlap (c's own are moved in order).
      const std::size_t wait = std::min(c, (4 * o_end + 8 * kChunk - 1) / (8 * kChunk));
      while (prefix.load(std::memory_order_acquire) < wait) std::this_thread::yield();
      const std::size_t t0 = c * kChunk, t1 = std::min(slots, t0 + kChunk);
      if (popcnt) move_chunk_popcnt(w, out, orig, num, t0, t1, o);
      else move_chunk<false>(w, out, orig, num, t0, t1, o);
      std::lock_guard<std::mutex> lock(mu);
      done[c] = 1;
      std::size_t p = prefix.load(std::memory_order_relaxed);
      while (p < chunks && done[p]) ++p;
      prefix.store(p, std::memory_order_release);
      // Spent: above the packed words of every chunk taken, below the records of every one
      // not done. (A chunk taken later may pack words there: they fault in again.)
      const auto lo = (reinterpret_cast<std::uintptr_t>(w + 4 * first_out(taken)) + kPage - 1) & ~(kPage - 1);
      const auto hi = reinterpret_cast<std::uintptr_t>(w + 8 * std::min(slots, p * kChunk)) & ~(kPage - 1);
      if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_DONTNEED);
    }
  });
}

}  // namespace

void write_output(DelaunayState& s, Triangulation& tri) {
  release_scratch(s);
  TetMesh& mesh = s.mesh;
  const std::size_t slots = mesh.size();
  // Pass 1: the bitmap of the real tets and the counts before each 64 slots (the records
  // keep their vertices for pass 2).
  // (on whole huge pages: at 1M points they are 1.3 MB, 320 pages of 4 KiB, whose first
  // writes cost 9.4 us each here; the mesh is giving pages back by now, so they add nothing
  // to the peak)
  const std::size_t words64 = (slots + 63) / 64;
  BigVector<std::uint64_t> bits;
  BigVector<std::uint32_t> before;
  reserve_scratch(bits, words64), reserve_scratch(before, words64 + 1);
  bits.assign(words64, 0);
  before.assign(words64 + 1, 0);
  parallel_for(s.rt, words64, [&](std::size_t w) {
    std::uint64_t b = 0;
    for (std::size_t i = 64 * w; i < std::min(slots, 64 * w + 64); ++i) {
      const TetId t = static_cast<TetId>(i);
      b |= std::uint64_t{!mesh.is_dead(t) && !mesh.is_ghost(t)} << (i & 63);
    }
    bits[w] = b;
  });
  for (std::size_t w = 0; w < words64; ++w)
    before[w + 1] = before[w] + Numbering::bits_set<false>(bits[w]);
  const std::size_t m = before[words64];
  const Numbering num{bits.data(), before.data()};
  const std::uint32_t* orig = unpack_orig(s, tri);
  // Pass 2: the vertices go to tri.tets and the links, renumbered, are packed down in place
  // (move_records()), so the mesh's record buffer becomes tri.neighbors.
  std::vector<std::int32_t> words = mesh.take_records();
  reserve_huge(tri.tets, 4 * m);
  move_records(s.rt, words, tri.tets, orig, num, slots);
  words.resize(4 * m);
  release_tail(words, 4 * m);
  tri.neighbors = std::move(words);
  write_vertex_map(s, tri);
}

}  // namespace dt3
