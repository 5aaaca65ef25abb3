// output.cpp - see output.hpp.
//
// Invariant used by the in-place move: real tet t gets output number o(t) <= t, and its four
// neighbour words go to positions 4 o .. 4 o + 3 of the buffer, which lie below t's own record
// (8 t .. 8 t + 7). Moving the tets in increasing slot order therefore only ever overwrites
// records already moved.
#include "phases/output.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <cstring>

#include "parallel/memory.hpp"

namespace dt3 {

namespace {

template <class T>
void free_vector(std::vector<T>& v) {
  std::vector<T>().swap(v);
}

void release_scratch(DelaunayState& s) {
  free_vector(s.vote), free_vector(s.owner), free_vector(s.scan);
  free_vector(s.flip_epoch), free_vector(s.loc), free_vector(s.nonstrict);
  free_vector(s.pending), free_vector(s.level), free_vector(s.suspects);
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

}  // namespace

void write_output(DelaunayState& s, Triangulation& tri) {
  release_scratch(s);
  TetMesh& mesh = s.mesh;
  const std::size_t slots = mesh.size();
  std::vector<std::uint32_t> scan;  // scan[t]: output number of t; scan[t + 1] > scan[t] iff real
  const std::size_t m = exclusive_scan(
      s.rt, slots,
      [&](std::size_t t) {
        TetId u = static_cast<TetId>(t);
        return !mesh.is_dead(u) && !mesh.is_ghost(u) ? 1u : 0u;
      },
      scan);
  auto real = [&](TetId t) { return scan[t + 1] != scan[t]; };
  reserve_huge(tri.tets, 4 * m);
  tri.tets.resize(4 * m);
  // Pass 1 (parallel): each real tet writes its vertices to tri.tets and rewrites its own
  // link words as output neighbour numbers (-1 on the hull); it reads only its own record.
  parallel_for(s.rt, slots, [&](std::size_t i) {
    const TetId t = static_cast<TetId>(i);
    if (!real(t)) return;
    const std::size_t o = scan[t];
    FacetRef* nb = mesh.neighbors(t);
    for (int k = 0; k < 4; ++k) {
      tri.tets[4 * o + k] = s.orig[mesh.vertex(t, k)];
      const TetId u = ref_tet(nb[k]);
      nb[k] = real(u) ? scan[u] : 0xFFFFFFFFu;  // -1 as int32
    }
  });
  // Pass 2 (in slot order, see the invariant at the top): pack the neighbour words.
  std::vector<std::int32_t> words = mesh.take_records();
  for (std::size_t t = 0; t < slots; ++t)
    if (scan[t + 1] != scan[t]) std::memmove(&words[4 * scan[t]], &words[8 * t + 4], 16);
  words.resize(4 * m);
  release_tail(words, 4 * m);
  tri.neighbors = std::move(words);
}

}  // namespace dt3
