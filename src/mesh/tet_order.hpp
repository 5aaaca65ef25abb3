// tet_order.hpp - renumbering the tet slots so that tets near in space are near in memory.
//
// The phases visit tets through their neighbour links, so which slot a tet lives in decides
// the cache misses. Points are in space-filling-curve order, so sorting the live tets by their
// smallest vertex id puts each vertex's tets together and neighbouring tets close by. Dead
// slots are dropped on the way (the mesh has none afterwards).
#pragma once

#include <vector>

#include "mesh/tet_mesh.hpp"
#include "parallel/parallel.hpp"

namespace dt3 {

inline constexpr TetId kNoTet = 0xFFFFFFFFu;

// Sorts the live tets by smallest vertex (ties keep slot order) and rewrites every link.
// new_id[old slot] = the tet's new slot, or kNoTet for a dead slot.
void sort_tets_by_vertex(const Runtime& rt, TetMesh& mesh, std::vector<TetId>& new_id);

}  // namespace dt3
