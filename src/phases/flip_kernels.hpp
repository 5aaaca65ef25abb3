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
// 4-4 on facet (x,y,z) between t = (x,y,z,d) and u = (x,y,z,e) when x, y, d, e are exactly
// coplanar and segment d-e crosses edge x-y, which has exactly four tets: t, u, w1 = (x,y,d,g)
// across t's facet opposite z, w2 = (x,y,e,g) across u's. The 2-3 would make the flat tet
// (x,y,d,e); instead the four tets around edge x-y become four around edge d-e, written into
// the same slots: A = t with x -> e, B = t with y -> e, C = w1 with x -> e, D = w1 with y -> e.
//
//              z                                  z
//            / | .                              / | .
//       x --d--+--e-- y     ------>        x   d--+--e   y     quad x,d,y,e in one plane,
//            . | /                              . | /           z above, g below it
//              g                                  g
//
// (Exactly coplanar quadruples are common on integer grids; without this flip the facet stays
// stuck until the repair, and the stuck regions grow as later rounds insert into them.)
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

enum FlipKind : std::uint8_t { kNone = 0, k23 = 1, k32 = 2, kStuck = 3, k44 = 4 };

inline bool flips(std::uint8_t kind) { return kind == k23 || kind == k32 || kind == k44; }

struct FlipPlan {
  std::uint8_t kind = kNone;
  std::uint8_t f = 0;      // facet of t
  std::uint8_t x = 0, y = 0;  // 3-2 and 4-4: slots in t of the edge's ends (3-2: x kept by P)
  TetId t = 0, u = 0, w = 0;  // w: the third tet of a 3-2, w1 of a 4-4
  TetId v = 0;                // w2 of a 4-4
};

// One winning flip: the tets it made (with the outer facets each must test next pass), the
// tets it consumed, and where each outer facet of a consumed tet went. A neighbour flipped in
// the same pass finds its new partner facet here (phase B, relink).
struct Executed {
  TetId made[4];
  std::uint8_t mask[4];
  int count;
  TetId old[4];
  FacetRef moved[4][4];  // moved[k][h]: the new facet that old facet (old[k], h) became
  int olds;

  void begin(int made_count, int old_count) {
    count = made_count, olds = old_count;
    for (auto& row : moved)
      for (auto& r : row) r = kNoFacet;
  }
  bool made_here(TetId t) const {  // one of this flip's own tets (an inner facet's other side)
    for (int j = 0; j < count; ++j)
      if (made[j] == t) return true;
    return false;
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

// The 2, 3 or 4 tets a plan consumes.
int touched_tets(const FlipPlan& p, TetId out[4]);
// Tets a plan makes: 3, 2 or 4.
inline int made_count(std::uint8_t kind) { return kind == k23 ? 3 : kind == k32 ? 2 : 4; }

// Phase A: writes the made tets (slots t, u and `fresh` for a 2-3; t and u for a 3-2) with
// their outer links still naming the consumed tets' facets, and fills `ex`.
void exec_23(DelaunayState& s, const FlipPlan& p, TetId fresh, Executed& ex);
void exec_32(DelaunayState& s, const FlipPlan& p, Executed& ex);
void exec_44(DelaunayState& s, const FlipPlan& p, Executed& ex);

// Phase B: outer links that name a facet of a tet flipped in the same pass (owner >= 0)
// follow that flip's record in `done`; the others get their back link.
void relink(DelaunayState& s, const std::vector<Executed>& done, const Executed& ex);

}  // namespace flip_impl
}  // namespace dt3
