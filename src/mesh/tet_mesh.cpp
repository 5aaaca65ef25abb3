// tet_mesh.cpp - slot management and the invariant check of the tet mesh.
#include "mesh/tet_mesh.hpp"

#include <algorithm>
#include <array>
#include <sstream>

#include "dt3/error.hpp"
#include "parallel/memory.hpp"
#include "predicates/predicates.hpp"

namespace dt3 {

void check_tet_slots(std::size_t slots) {
  if (slots > kMaxTets)
    throw Error(ErrorCode::kResources,
                "mesh needs " + std::to_string(slots) + " tets, more than the supported " +
                    std::to_string(kMaxTets) + " (32-bit facet links)");
}

void TetMesh::resize(std::size_t slots) {
  check_tet_slots(slots);
  // New slots are dead: every word kDeadVertex. Their links mean nothing (a killed slot keeps
  // its old ones too) and nothing reads them; a second pass that wrote kNoFacet there took
  // 11 ms of one thread for the last batch of 1M points (6M slots; the fill itself, 7 ms).
  grow_to(data_, 8 * slots, static_cast<std::int32_t>(kDeadVertex));
}

void TetMesh::reserve(std::size_t slots) {
  reserve_huge(data_, 8 * std::min(slots, kMaxTets));
}

bool link_edge_pairs(TetMesh& mesh, std::vector<std::pair<std::uint64_t, FacetRef>>& by_edge) {
  std::sort(by_edge.begin(), by_edge.end());
  for (std::size_t k = 0; k < by_edge.size(); k += 2) {
    if (k + 1 == by_edge.size() || by_edge[k].first != by_edge[k + 1].first) return false;
    if (k + 2 < by_edge.size() && by_edge[k + 2].first == by_edge[k].first) return false;
    mesh.link(by_edge[k].second, by_edge[k + 1].second);
  }
  return true;
}

int local_index(const TetMesh& mesh, TetId t, VertexId v) {
  const VertexId* tv = mesh.tet(t);
  for (int i = 0; i < 4; ++i)
    if (tv[i] == v) return i;
  return -1;
}

namespace {

// True iff (x0,x1,x2) is a cyclic rotation of the reverse of (y0,y1,y2).
bool opposite_cycles(const VertexId x[3], const VertexId y[3]) {
  for (int s = 0; s < 3; ++s)
    if (x[0] == y[s] && x[1] == y[(s + 2) % 3] && x[2] == y[(s + 1) % 3]) return true;
  return false;
}

std::string check_tet(const TetMesh& mesh, TetId t, const double* xyz) {
  std::ostringstream why;
  const VertexId* v = mesh.tet(t);
  int ghosts = 0;
  for (int i = 0; i < 4; ++i) ghosts += v[i] == kGhostVertex;
  if (ghosts > 1) return "tet " + std::to_string(t) + " has " + std::to_string(ghosts) + " ghost vertices";
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (v[i] == v[j]) why << "tet " << t << " repeats vertex " << v[i];
  if (!why.str().empty()) return why.str();
  if (xyz && ghosts == 0) {
    const double* p[4];
    for (int i = 0; i < 4; ++i) p[i] = xyz + 3 * std::size_t{v[i]};
    if (orient3d(p[0], p[1], p[2], p[3]) != Sign::kPositive)
      return "tet " + std::to_string(t) + " is not positively oriented";
  }
  for (int f = 0; f < 4; ++f) {
    FacetRef r = mesh.neighbor(t, f);
    if (r == kNoFacet || ref_tet(r) >= mesh.size() || mesh.is_dead(ref_tet(r)))
      return "tet " + std::to_string(t) + " facet " + std::to_string(f) + " has no live neighbour";
    if (mesh.link_at(r) != make_ref(t, f))
      return "link of tet " + std::to_string(t) + " facet " + std::to_string(f) + " not symmetric";
    TetId u = ref_tet(r);
    int g = ref_facet(r);
    VertexId x[3], y[3];
    for (int k = 0; k < 3; ++k) {
      x[k] = v[kFacetVertex[f][k]];
      y[k] = mesh.vertex(u, kFacetVertex[g][k]);
    }
    if (!opposite_cycles(x, y))
      return "facet " + std::to_string(f) + " of tet " + std::to_string(t) + " and facet " +
             std::to_string(g) + " of tet " + std::to_string(u) + " do not match";
  }
  return {};
}

// Local checks cannot see a mesh that folds over itself (a hull vertex whose tets cover 4*pi
// with every facet matched); a triangle held by more than two tets gives it away.
std::string check_repeated_triangles(const TetMesh& mesh) {
  std::vector<std::array<VertexId, 3>> tri;
  for (TetId t = 0; t < mesh.size(); ++t) {
    if (mesh.is_dead(t)) continue;
    for (int f = 0; f < 4; ++f) {
      std::array<VertexId, 3> x;
      for (int k = 0; k < 3; ++k) x[k] = mesh.vertex(t, kFacetVertex[f][k]);
      std::sort(x.begin(), x.end());
      tri.push_back(x);
    }
  }
  std::sort(tri.begin(), tri.end());
  for (std::size_t i = 2; i < tri.size(); ++i)
    if (tri[i] == tri[i - 2])
      return "triangle (" + std::to_string(tri[i][0]) + ", " + std::to_string(tri[i][1]) + ", " +
             std::to_string(tri[i][2]) + ") lies on more than two tets: the mesh folds";
  return {};
}

}  // namespace

std::string check_mesh(const TetMesh& mesh, const double* xyz) {
  for (TetId t = 0; t < mesh.size(); ++t) {
    if (mesh.is_dead(t)) continue;
    std::string why = check_tet(mesh, t, xyz);
    if (!why.empty()) return why;
  }
  return check_repeated_triangles(mesh);
}

}  // namespace dt3
