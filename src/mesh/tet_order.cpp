// tet_order.cpp - see tet_order.hpp.
#include "mesh/tet_order.hpp"

#include <algorithm>

#include "order/radix_sort.hpp"
#include "parallel/memory.hpp"

namespace dt3 {

void sort_tets_by_vertex(const Runtime& rt, TetMesh& mesh, std::vector<TetId>& new_id) {
  const std::size_t slots = mesh.size();
  std::size_t live = 0;
  {
    KeyedList items;
    std::vector<std::uint32_t> scan;
    compact(
        rt, slots, [&](std::size_t t) { return !mesh.is_dead(static_cast<TetId>(t)); },
        [&](std::size_t t) {
          const VertexId* v = mesh.tet(static_cast<TetId>(t));  // the ghost id is the largest
          return KeyedIndex{std::min(std::min(v[0], v[1]), std::min(v[2], v[3])),
                            static_cast<std::uint32_t>(t)};
        },
        items, scan);
    std::vector<std::uint32_t>().swap(scan);
    radix_sort(rt, items, 32);
    live = items.size();
    new_id.resize(slots);
    parallel_for(rt, slots, [&](std::size_t t) { new_id[t] = kNoTet; });
    parallel_for(rt, live, [&](std::size_t i) { new_id[items[i].index] = static_cast<TetId>(i); });
  }  // the sort's arrays are freed before the second record buffer is touched
  std::vector<std::int32_t> records;
  reserve_huge(records, 8 * std::max(live, mesh.capacity()));  // the mesh grows on from here
  records.resize(8 * live);
  parallel_for(rt, slots, [&](std::size_t old) {
    const TetId to = new_id[old];
    if (to == kNoTet) return;
    const VertexId* v = mesh.tet(static_cast<TetId>(old));
    auto* out = reinterpret_cast<std::uint32_t*>(&records[8 * std::size_t{to}]);
    for (int k = 0; k < 4; ++k) out[k] = v[k];
    for (int f = 0; f < 4; ++f) {
      FacetRef r = mesh.neighbor(static_cast<TetId>(old), f);
      out[4 + f] = make_ref(new_id[ref_tet(r)], ref_facet(r));
    }
  });
  mesh.assign_records(std::move(records));
}

}  // namespace dt3
