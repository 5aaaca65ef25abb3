// output.hpp - from the working mesh to the Triangulation's arrays, without a second mesh.
#pragma once

#include "dt3/triangulate.hpp"
#include "phases/state.hpp"

namespace dt3 {

// Frees the state's working arrays (votes, owners, point locations, flip lists) and turns the
// mesh into tri.tets and tri.neighbors: the real tets, numbered in slot order, with input
// point indices. The mesh's record buffer becomes tri.neighbors in place and its spent pages
// are released while tri.tets fills, so the peak stays about one mesh, not one and a half;
// tri.vertex_map comes last, from the merged duplicates.
// The mesh is empty afterwards.
void write_output(DelaunayState& s, Triangulation& tri);

}  // namespace dt3
