// output.cpp - see output.hpp.
//
// Invariant used by the in-place move: real tet t gets output number o(t) <= t (numbers follow
// slot order, skipping ghosts and dead slots), and its four neighbour words go to positions
// 4 o .. 4 o + 3 of the buffer, which lie below t's own record (8 t .. 8 t + 7). Moving the tets in increasing slot order therefore only ever overwrites
// records already moved.
#include "phases/output.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <cstring>

#include "mesh/tet_order.hpp"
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

}  // namespace

void write_output(DelaunayState& s, Triangulation& tri) {
  release_scratch(s);
  TetMesh& mesh = s.mesh;
  const std::size_t slots = mesh.size();
  // Output numbers in slot order without a per-tet scan array: each chunk counts its real
  // tets, then numbers them from its chunk's offset.
  const int chunks = slots < 65536 ? 1 : s.rt.threads;
  auto begin_of = [&](int c) { return slots * static_cast<std::size_t>(c) / chunks; };
  auto real = [&](TetId t) { return !mesh.is_dead(t) && !mesh.is_ghost(t); };
  std::vector<std::size_t> base(chunks + 1, 0);
  parallel_tasks(s.rt, chunks, [&](int c) {
    std::size_t count = 0;  // local: the neighbouring base entries share a cache line
    for (std::size_t t = begin_of(c); t < begin_of(c + 1); ++t) count += real(static_cast<TetId>(t));
    base[c + 1] = count;
  });
  for (int c = 0; c < chunks; ++c) base[c + 1] += base[c];
  const std::size_t m = base[chunks];
  reserve_huge(tri.tets, 4 * m);
  tri.tets.resize(4 * m);
  // Pass 1: each real tet writes its input vertex ids to tri.tets, then its output number
  // over its first vertex word (kNoTet for the others); it touches only its own record.
  parallel_tasks(s.rt, chunks, [&](int c) {
    std::size_t o = base[c];
    for (std::size_t i = begin_of(c); i < begin_of(c + 1); ++i) {
      const TetId t = static_cast<TetId>(i);
      VertexId* v = mesh.tet(t);
      if (!real(t)) {
        v[0] = kNoTet;
        continue;
      }
      for (int k = 0; k < 4; ++k) tri.tets[4 * o + k] = s.orig[v[k]];
      v[0] = static_cast<VertexId>(o++);
    }
  });
  free_vector(s.orig);
  // Pass 2: links become output neighbour numbers (kNoTet = -1 as int32 on the hull).
  parallel_for(s.rt, slots, [&](std::size_t i) {
    const TetId t = static_cast<TetId>(i);
    if (mesh.vertex(t, 0) == kNoTet) return;
    FacetRef* nb = mesh.neighbors(t);
    for (int k = 0; k < 4; ++k) nb[k] = mesh.vertex(ref_tet(nb[k]), 0);
  });
  // Pass 3 (in slot order, see the invariant at the top): pack the neighbour words.
  std::vector<std::int32_t> words = mesh.take_records();
  for (std::size_t t = 0; t < slots; ++t) {
    const auto o = static_cast<std::uint32_t>(words[8 * t]);
    if (o != kNoTet) std::memmove(&words[4 * std::size_t{o}], &words[8 * t + 4], 16);
  }
  words.resize(4 * m);
  release_tail(words, 4 * m);
  tri.neighbors = std::move(words);
}

}  // namespace dt3
