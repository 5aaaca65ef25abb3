// tet_mesh.hpp - the tetrahedral mesh: flat arrays, no per-tet objects, no pointers.
//
// Per tet t, in one 32-byte record (so a visit costs one cache miss, not two): vertex ids
// data_[8t .. 8t+3] and neighbour links data_[8t+4 .. 8t+7]. Neighbour i lies
// across the facet opposite vertex i, and a link stores 4*tet + facet, so the neighbour's facet
// index comes with it (no search for the mirror facet).
//
// Orientation (dt3's one convention, VTK/Gmsh): every real tet (v0,v1,v2,v3) has
// det[v1-v0, v2-v0, v3-v0] > 0. The outward facet opposite vertex i lists
// kFacetVertex[i] = (1,2,3), (0,3,2), (0,1,3), (0,2,1): ((i+1, i+2, i+3) mod 4, reversed when i
// is odd).
//
// Ghosts: one infinite vertex kGhostVertex closes the hull. A ghost tet holds it in any slot;
// its other three vertices are a hull facet, ordered as if the infinite vertex sat on the
// outer side of that facet (so the ghost is "positive" too). Every facet of every tet therefore
// has a neighbour; no code path special-cases the boundary.
//
// Invariants (check_mesh verifies them): links are symmetric (adj[adj[r]] == r); the two sides
// of a facet hold the same three vertices in opposite cyclic order; a tet holds at most one
// ghost vertex; dead tets (free slots) are never linked from a live tet.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dt3 {

using VertexId = std::uint32_t;  // index of a (deduplicated, sorted) point
using TetId = std::uint32_t;     // index of a tet slot
using FacetRef = std::uint32_t;  // 4 * tet + facet

inline constexpr VertexId kGhostVertex = 0xFFFFFFFFu;
inline constexpr VertexId kDeadVertex = 0xFFFFFFFEu;  // first vertex of a free slot
inline constexpr FacetRef kNoFacet = 0xFFFFFFFFu;
// FacetRef packs 4*t+f in 32 bits; the last values are kept for markers.
inline constexpr std::size_t kMaxTets = (std::size_t{1} << 30) - 2;
inline constexpr std::size_t kMaxVertices = 0xFFFFFFF0u;

constexpr FacetRef make_ref(TetId t, int f) { return (t << 2) | static_cast<FacetRef>(f); }
constexpr TetId ref_tet(FacetRef r) { return r >> 2; }
constexpr int ref_facet(FacetRef r) { return static_cast<int>(r & 3u); }

// Outward-oriented facets of a positive tet.
inline constexpr int kFacetVertex[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
// The six edges (i < j) and, for edge e, the two other local vertices.
inline constexpr int kEdgeVertex[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

class TetMesh {
 public:
  std::size_t size() const { return data_.size() / 8; }  // slots, live or dead

  VertexId* tet(TetId t) { return word(8 * std::size_t{t}); }
  const VertexId* tet(TetId t) const { return word(8 * std::size_t{t}); }
  VertexId vertex(TetId t, int i) const { return *word(8 * std::size_t{t} + i); }
  FacetRef neighbor(TetId t, int f) const { return *word(8 * std::size_t{t} + 4 + f); }
  FacetRef* neighbors(TetId t) { return word(8 * std::size_t{t} + 4); }
  const FacetRef* neighbors(TetId t) const { return word(8 * std::size_t{t} + 4); }
  // The link stored at facet r (4 * tet + facet).
  FacetRef& link_at(FacetRef r) { return *word(8 * std::size_t{ref_tet(r)} + 4 + ref_facet(r)); }
  FacetRef link_at(FacetRef r) const { return *word(8 * std::size_t{ref_tet(r)} + 4 + ref_facet(r)); }

  bool is_dead(TetId t) const { return vertex(t, 0) == kDeadVertex; }
  // Local slot of the ghost vertex, or -1 for a real tet. (Hot: inline and branch-light.)
  int ghost_slot(TetId t) const {
    const VertexId* v = tet(t);
    int mask = (v[0] == kGhostVertex) | (v[1] == kGhostVertex) << 1 | (v[2] == kGhostVertex) << 2 |
               (v[3] == kGhostVertex) << 3;
    return mask ? __builtin_ctz(static_cast<unsigned>(mask)) : -1;
  }
  bool is_ghost(TetId t) const {
    const VertexId* v = tet(t);
    return (v[0] == kGhostVertex) | (v[1] == kGhostVertex) | (v[2] == kGhostVertex) |
           (v[3] == kGhostVertex);
  }

  void set_tet(TetId t, VertexId a, VertexId b, VertexId c, VertexId d) {
    VertexId* v = tet(t);
    v[0] = a, v[1] = b, v[2] = c, v[3] = d;
  }
  // Tet t as w with w[f] replaced by x, in one 16-byte store: a later 16-byte load of the
  // record (the cavity kernel's test of a neighbour for markers) cannot take its value from
  // four narrower stores still in flight, and waits. (w is read word by word, and the record put
  // together in a register, for the same reason.)
  void set_tet_replacing(TetId t, const VertexId* w, int f, VertexId x) {
#if defined(__SSE2__)
    alignas(16) static constexpr std::uint32_t kLane[4][4] = {
        {~0u, 0, 0, 0}, {0, ~0u, 0, 0}, {0, 0, ~0u, 0}, {0, 0, 0, ~0u}};
    const __m128i lane = _mm_load_si128(reinterpret_cast<const __m128i*>(kLane[f]));
    auto word = [&](int k) { return static_cast<int>(w[k]); };
    const __m128i old = _mm_setr_epi32(word(0), word(1), word(2), word(3));
    const __m128i put = _mm_and_si128(lane, _mm_set1_epi32(static_cast<int>(x)));
    const __m128i rec = _mm_or_si128(_mm_andnot_si128(lane, old), put);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(tet(t)), rec);
#else
    VertexId* v = tet(t);
    for (int k = 0; k < 4; ++k) v[k] = k == f ? x : w[k];
#endif
  }
  // Links facet fa of ta and facet fb of tb to each other.
  void link(TetId ta, int fa, TetId tb, int fb) { link(make_ref(ta, fa), make_ref(tb, fb)); }
  void link(FacetRef a, FacetRef b) {
    link_at(a) = b;
    link_at(b) = a;
  }
  void set_neighbor(FacetRef from, FacetRef to) { link_at(from) = to; }

  // Grows to `slots` tets (new slots dead). Throws dt3::Error(kResources) past kMaxTets.
  void resize(std::size_t slots);
  void reserve(std::size_t slots);
  void kill(TetId t) { tet(t)[0] = kDeadVertex; }
  // Takes over a whole new set of records (8 words per tet), e.g. after a renumbering.
  void assign_records(std::vector<std::int32_t>&& records) { data_ = std::move(records); }
  // Gives the record buffer away (the mesh is empty afterwards): the output reuses it in
  // place as its neighbour array instead of allocating a second mesh-sized one.
  std::vector<std::int32_t> take_records() { return std::move(data_); }
  std::size_t capacity() const { return data_.capacity() / 8; }
  static constexpr std::size_t kRecordBytes = 8 * sizeof(std::int32_t);  // per slot
  // The reserved, not yet constructed bytes of slots [size(), size() + k), or nullptr when
  // they exceed the capacity: for faulting the pages in before resize() writes them.
  void* spare_bytes(std::size_t k) {
    return size() + k <= capacity() ? static_cast<void*>(data_.data() + data_.size()) : nullptr;
  }
  // The reservation of the records, [reserved_begin(), reserved_end()).
  const void* reserved_begin() const { return data_.data(); }
  const void* reserved_end() const { return data_.data() + data_.capacity(); }

  // Every record as unsigned words, for tests that compare whole meshes.
  std::vector<std::uint32_t> records() const { return {tet(0), tet(0) + data_.size()}; }

 private:
  // The words are stored as int32 so that the buffer can become the output's
  // std::vector<int32_t> neighbour array; they are read and written as uint32 (access through
  // the unsigned counterpart of the stored type is allowed aliasing).
  VertexId* word(std::size_t i) { return reinterpret_cast<VertexId*>(data_.data() + i); }
  const VertexId* word(std::size_t i) const {
    return reinterpret_cast<const VertexId*>(data_.data() + i);
  }
  std::vector<std::int32_t> data_;
};

// Throws dt3::Error(kResources) when `slots` tets exceed kMaxTets (32-bit facet links);
// TetMesh::resize calls it before it allocates, and tests call it with sizes never allocated.
void check_tet_slots(std::size_t slots);

// The key of edge {a, b} for link_edge_pairs (the same for either order).
inline std::uint64_t edge_key(VertexId a, VertexId b) {
  return (std::uint64_t{a < b ? a : b} << 32) | (a < b ? b : a);
}

// Links the facets of `by_edge` (edge key, facet) two by two, each pair on one edge: the new
// facets of a filled cavity meet so across the edges of its boundary. Sorts by_edge; false
// when an edge has other than two facets (the boundary was not closed).
bool link_edge_pairs(TetMesh& mesh, std::vector<std::pair<std::uint64_t, FacetRef>>& by_edge);

// Local index (0..3) of vertex v in tet t, or -1.
int local_index(const TetMesh& mesh, TetId t, VertexId v);

// Combinatorial check of every invariant above, and that no triangle lies on more than two
// tets (the mesh does not fold over itself); also, when xyz is given, that every real tet is
// positively oriented (exact). Returns an empty string when all hold, else the first
// violation in words.
std::string check_mesh(const TetMesh& mesh, const double* xyz = nullptr);

}  // namespace dt3
