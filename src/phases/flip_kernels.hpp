// flip_kernels.hpp - the 2-3 and 3-2 flips themselves, shared by the two schedules that run
// them: the vote-based passes (flip.cpp) and the per-thread local flipping (flip_local.cpp).
//
// 2-3 on facet (a,b,c) between t = (.., d) and u = (.., e): T_z = t with z replaced by e, for
// each facet vertex z; T_z keeps t's outer facet opposite z and u's outer facet opposite z.
//
//          d                           d
//        / | .                       / | .
//       a--+--c       ------>       a--|--c     three tets around the new edge d-e
//        . | /                       . | /
//          e   (facet abc between)     e
//
// 3-2 on edge (p,q) with exactly three tets t = (p,q,r,d), u = (p,q,r,e), w = (p,q,d,e):
// P = t with q replaced by e (keeps p), Q = t with p replaced by e (keeps q); triangle r,d,e
// becomes their common facet.
//
// A flip is taken only when every real tet it makes has exact positive volume. The inner
// facets of a flip's result are locally Delaunay (of five points in convex position exactly
// one of the two triangulations is Delaunay under the perturbation), so each made tet carries
// the mask of its outer facets, the only ones to test again.
#pragma once

#include <vector>

#include "phases/state.hpp"

namespace dt3 {

// Named (not anonymous) because FlipWork, declared in state.hpp, holds these types.
namespace flip_impl {

enum FlipKind : std::uint8_t { kNone = 0, k23 = 1, k32 = 2, kStuck = 3 };

struct FlipPlan {
  std::uint8_t kind = kNone;
  std::uint8_t f = 0;      // facet of t
  std::uint8_t x = 0, y = 0;  // 3-2: slots in t of the edge's ends (x kept by P, y by Q)
  TetId t = 0, u = 0, w = 0;
};

// One winning flip: the tets it made (with the outer facets each must test next pass), the
// tets it consumed, and where each outer facet of a consumed tet went. A neighbour flipped in
// the same pass finds its new partner facet here (phase B, relink).
struct Executed {
  TetId made[3];
  std::uint8_t mask[3];
  int count;
  TetId old[3];
  FacetRef moved[3][4];  // moved[k][h]: the new facet that old facet (old[k], h) became
  int olds;

  void begin(int made_count, int old_count) {
    count = made_count, olds = old_count;
    for (auto& row : moved)
      for (auto& r : row) r = kNoFacet;
  }
  FacetRef moved_facet(FacetRef r) const {
    int k = 0;
    while (old[k] != ref_tet(r)) ++k;
    return moved[k][ref_facet(r)];
  }
};

// The flip that makes facet f of t locally Delaunay: k23 or k32 when one can be taken,
// kStuck when the facet is non-Delaunay but neither flip is possible, kNone when it is
// locally Delaunay already.
FlipPlan plan_facet(const DelaunayState& s, TetId t, int f);

// The first facet in `mask` whose flip can be taken (else kStuck if some facet is
// non-Delaunay, else kNone).
FlipPlan plan_for(const DelaunayState& s, TetId t, unsigned mask);

// The 2 or 3 tets a plan consumes.
int touched_tets(const FlipPlan& p, TetId out[3]);

// Phase A: writes the made tets (slots t, u and `fresh` for a 2-3; t and u for a 3-2) with
// their outer links still naming the consumed tets' facets, and fills `ex`.
void exec_23(DelaunayState& s, const FlipPlan& p, TetId fresh, Executed& ex);
void exec_32(DelaunayState& s, const FlipPlan& p, Executed& ex);

// Phase B: outer links that name a facet of a tet flipped in the same pass (owner >= 0)
// follow that flip's record in `done`; the others get their back link.
void relink(DelaunayState& s, const std::vector<Executed>& done, const Executed& ex);

}  // namespace flip_impl
}  // namespace dt3
