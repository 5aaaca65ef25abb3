// output.cpp - see output.hpp.
//
// Invariant used by the in-place move: real tet t gets output number o(t) <= t (numbers follow
// slot order, skipping ghosts and dead slots), and its four neighbour words go to positions
// 4 o .. 4 o + 3 of the buffer, which lie below t's own record (8 t .. 8 t + 7). Moving the
// tets in increasing slot order therefore only ever overwrites records already moved, and
// the words between 4 o and 8 t are spent.
#include "phases/output.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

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

// Pass 2 over slots [lo, hi): each real tet's links become output neighbour numbers.
template <bool kPopcnt>
[[gnu::always_inline]] inline void renumber_links(TetMesh& mesh, const Numbering& num, std::size_t lo,
                                                  std::size_t hi) {
  for (std::size_t i = lo; i < hi; ++i) {
    const TetId t = static_cast<TetId>(i);
    if (!num.real(t)) continue;
    FacetRef* nb = mesh.neighbors(t);
    for (int k = 0; k < 4; ++k) nb[k] = num.of<kPopcnt>(ref_tet(nb[k]));
  }
}

#if (defined(__x86_64__) || defined(__i386__)) && defined(__GNUC__) && !defined(__POPCNT__)
#define DT3_POPCNT_TARGET __attribute__((target("popcnt")))
bool have_popcnt() { return __builtin_cpu_supports("popcnt"); }
#else
#define DT3_POPCNT_TARGET
bool have_popcnt() { return true; }  // the target has it, or the builtin is the best count there
#endif

DT3_POPCNT_TARGET void renumber_links_popcnt(TetMesh& mesh, const Numbering& num, std::size_t lo,
                                             std::size_t hi) {
  renumber_links<true>(mesh, num, lo, hi);
}

// The input index of each vertex (orig unpacked), in tri.vertex_map's storage: its pages are
// faulted in here once and serve twice, as the lookup of pass 3 and then as the map (fresh
// pages for the lookup alone cost 0.015 s at 1M points; the packed list read directly, 0.04 s).
// Allocated after the points are freed, so that it adds nothing to the peak.
const std::uint32_t* unpack_orig(DelaunayState& s, Triangulation& tri) {
  reserve_huge(tri.vertex_map, s.inputs);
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

}  // namespace

void write_output(DelaunayState& s, Triangulation& tri) {
  release_scratch(s);
  TetMesh& mesh = s.mesh;
  const std::size_t slots = mesh.size();
  // Pass 1: the bitmap of the real tets and the counts before each 64 slots (the records
  // keep their vertices for pass 3).
  const std::size_t words64 = (slots + 63) / 64;
  std::vector<std::uint64_t> bits(words64, 0);
  std::vector<std::uint32_t> before(words64 + 1, 0);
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
  // Pass 2: links become output neighbour numbers.
  const bool popcnt = have_popcnt();
  constexpr std::size_t kSlots = 4096;
  parallel_blocks(s.rt, (slots + kSlots - 1) / kSlots, [&](std::size_t c) {
    const std::size_t lo = c * kSlots, hi = std::min(slots, lo + kSlots);
    if (popcnt) renumber_links_popcnt(mesh, num, lo, hi);
    else renumber_links<false>(mesh, num, lo, hi);
  });
  const std::uint32_t* orig = unpack_orig(s, tri);
  // Pass 3, in slot order (see the invariant at the top): the vertices go to tri.tets, grown
  // chunk by chunk (so its pages are touched only as it fills), and the neighbour words are packed
  // down in place. The records between the packed words and the current slot are spent:
  // their pages go back to the kernel as it goes, so the output replaces the mesh page for
  // page instead of adding tri.tets to it (1M points: peak 408 -> 357 MB).
  std::vector<std::int32_t> words = mesh.take_records();
  reserve_huge(tri.tets, 4 * m);
  // Released in whole 2 MiB pages: the records sit on huge pages, and cutting one up costs a
  // split (measured at 1M points: 0.41 s for the pass with 4 KiB steps, 0.05 s with 2 MiB).
  const std::uintptr_t page = std::uintptr_t{2} << 20;
  constexpr std::size_t kChunk = std::size_t{1} << 16;  // slots (2 MiB of records)
  std::size_t o = 0;
  std::uint32_t* out = nullptr;
  for (std::size_t t0 = 0; t0 < slots; t0 += kChunk) {
    const std::size_t t1 = std::min(slots, t0 + kChunk);
    tri.tets.resize(4 * std::size_t{before[(t1 + 63) / 64]});  // this chunk's tets (in cache)
    out = tri.tets.data();
    std::int32_t* w = words.data();
    for (std::size_t t = t0; t < t1; ++t) {
      if (!num.real(static_cast<TetId>(t))) continue;
      for (int k = 0; k < 4; ++k) out[4 * o + k] = orig[static_cast<VertexId>(w[8 * t + k])];
      for (int k = 0; k < 4; ++k) w[4 * o + k] = w[8 * t + 4 + k];  // 4 o + 3 < 8 t + 4
      ++o;
    }
    // spent: words [4 o, 8 t1)
    const auto lo = (reinterpret_cast<std::uintptr_t>(w + 4 * o) + page - 1) & ~(page - 1);
    const auto hi = reinterpret_cast<std::uintptr_t>(w + 8 * t1) & ~(page - 1);
    if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_DONTNEED);
  }
  words.resize(4 * m);
  release_tail(words, 4 * m);
  tri.neighbors = std::move(words);
  write_vertex_map(s, tri);
}

}  // namespace dt3
