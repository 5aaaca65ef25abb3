// predicates.hpp - exact geometric predicates for dt3 (depends on nothing else in dt3).
//
// Layers, cheapest first (after Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast
// Robust Geometric Predicates", DCG 1997):
//   1. a floating-point evaluation with a proven error bound: a static bound computed once from
//      the input's bounding box (class Predicates), else a semi-static bound scaled by the
//      permanent of the actual operands (the free functions);
//   2. exact arithmetic on floating-point expansions, only when the filter cannot decide;
//   3. symbolic perturbation for insphere (below), only when the exact value is zero.
//
// Signs follow dt3's one orientation convention, the VTK/Gmsh one:
//   orient3d(a,b,c,d) > 0  <=>  det[b-a, c-a, d-a] > 0  <=>  (a,b,c,d) is a positive tet
//   (the reference tet (0,0,0),(1,0,0),(0,1,0),(0,0,1) is positive). This is the opposite of
//   Shewchuk's orient3d.
//   insphere_exact(a,b,c,d,e) > 0  <=>  e strictly inside the circumsphere of a positive (a,b,c,d);
//   the sign reverses when (a,b,c,d) is negative; zero when the five points are co-spherical.
//
// Symbolic perturbation (Devillers & Teillaud, SODA 2003; the scheme CGAL uses): the lifted
// height |p|^2 of every point p is raised by eps^(rank p), where rank is p's position in the
// lexicographic order of (x, y, z) counted from the largest point down (rank 1 = largest), so
// with 0 < eps infinitesimal the largest point gets the largest raise and decides first: a
// tie is broken by the largest of the five points whose cofactor (an orient3d with e in its
// slot) is nonzero; e itself always is, and then e is outside. The key is a
// fixed total order on coordinates, never an index, an address or a thread id, so the perturbed
// Delaunay triangulation of a point set is unique and independent of input order, thread count
// and schedule. Only insphere is perturbed; orient3d is exact and may return Zero. For a positive
// (a,b,c,d) and e distinct from all four, insphere() never returns Zero. CGAL's
// Delaunay_triangulation_3 uses the same scheme and order, so both give the same tets on
// degenerate input too.
//
// Supported coordinates: every coordinate is 0 or has magnitude in
// [kMinMagnitude, kMaxMagnitude] = [2^-140, 2^140] (about 7.2e-43 .. 1.4e42). Then every
// coordinate is a multiple of 2^-192 and every product the exact stage forms (degree <= 5 in
// coordinates or coordinate differences) lies between 2^-960 and 2^730: no overflow and no
// underflow, so the expansions are exact and the filters' bounds hold.
// first_unsupported_coordinate() finds anything else; the predicates themselves do not check
// (hot path).
//
// The fast paths (filters) are defined inline in predicates_inline.hpp, included at the end of
// this header; they are safe in any translation unit (no FMA contraction, see fp_filters.hpp),
// but -ffast-math is rejected. The exact stage and the perturbation are out of line.
#pragma once

#include <cstddef>
#include <cstdint>

namespace dt3 {

enum class Sign : int { kNegative = -1, kZero = 0, kPositive = 1 };

inline constexpr Sign operator-(Sign s) { return static_cast<Sign>(-static_cast<int>(s)); }

inline constexpr double kMinMagnitude = 0x1p-140;
inline constexpr double kMaxMagnitude = 0x1p140;

// True iff x is finite and 0 or kMinMagnitude <= |x| <= kMaxMagnitude.
bool coordinate_in_range(double x) noexcept;

// Index of the first coordinate (0 .. 3n-1) of xyz[0..3n) outside the supported range (NaN and
// Inf included), or SIZE_MAX when all are supported.
std::size_t first_unsupported_coordinate(const double* xyz, std::size_t n) noexcept;

// Semi-static filter, then exact. Points are const double[3].
Sign orient3d(const double* a, const double* b, const double* c, const double* d) noexcept;
Sign insphere_exact(const double* a, const double* b, const double* c, const double* d,
                    const double* e) noexcept;
// Perturbed insphere. Precondition: orient3d(a,b,c,d) == kPositive; e differs from a, b, c, d.
// Never returns kZero under the precondition.
Sign insphere(const double* a, const double* b, const double* c, const double* d,
              const double* e) noexcept;

// Lexicographic (x, then y, then z) comparison: the total order of the perturbation.
// Returns true iff p < q.
bool lex_less(const double* p, const double* q) noexcept;

// Same predicates with a static filter: the bound is computed once from a box that holds every
// point the object is ever asked about, so the fast path is one comparison. Falls back to the
// semi-static filter, then exact. Cheap to copy; thread-safe (no mutable state).
class Predicates {
 public:
  // lo/hi: the bounding box (lo[i] <= hi[i]) of every point that will be passed, with
  // supported coordinates. lo == nullptr or hi == nullptr: no box yet; the static filter is
  // disabled (every call goes to the semi-static filter), results are the same.
  Predicates(const double lo[3], const double hi[3]) noexcept;
  Sign orient3d(const double* a, const double* b, const double* c, const double* d) const noexcept;
  Sign insphere_exact(const double* a, const double* b, const double* c, const double* d,
                      const double* e) const noexcept;
  Sign insphere(const double* a, const double* b, const double* c, const double* d,
                const double* e) const noexcept;
  // insphere() of two tets t0, t1 (their four points each) against one point e, into
  // out[0], out[1]: the filter of both in one pass (the same values as two calls).
  void insphere_pair(const double* const t0[4], const double* const t1[4], const double* e,
                     Sign out[2]) const noexcept;

  // The same, with the static filter's decisions added to `tally` instead of the thread's
  // counters; the caller counts them (count_static()) once for many calls, as the cavity
  // kernel's walk and cavity search do. A count per call is a load and a store of one word
  // in thread-local storage, 60 of them per inserted point: counted once per search instead,
  // 200K uniform points on 1 thread took 0.7% fewer instructions, and 1M (2 threads, 24
  // interleaved runs) 0.994 of the insertion time, 400K (1 thread, pinned; 10 runs, twice)
  // 0.994 and 0.995. The other stages count as always. (The plain calls are these with a
  // count of their own: counting both words of the tally there would add a store.)
  struct Tally {
    std::uint64_t orient = 0, insphere = 0;
  };
  Sign orient3d(const double* a, const double* b, const double* c, const double* d, Tally& tally) const noexcept;
  Sign insphere_exact(const double* a, const double* b, const double* c, const double* d, const double* e,
                      Tally& tally) const noexcept;
  Sign insphere(const double* a, const double* b, const double* c, const double* d, const double* e,
                Tally& tally) const noexcept;
  void insphere_pair(const double* const t0[4], const double* const t1[4], const double* e, Sign out[2],
                     Tally& tally) const noexcept;
  // Adds a tally to the thread's counts.
  static void count_static(const Tally& tally) noexcept;

 private:
  double orient_bound_;
  double insphere_bound_;
};

// How often each stage decided, summed over all threads (running or exited) since the last
// reset. Counting uses thread-local counters (no locked instructions on the hot path). Every
// call counts once for the stage that decided it; insphere() whose exact value is zero counts
// insphere_exact and then insphere_perturbed, and the orient3d calls the perturbation makes
// count as orient3d calls. reset_predicate_counts() is meant for quiescent moments: an
// increment racing with it on another thread may survive the reset.
struct PredicateCounts {
  std::uint64_t orient_static = 0;     // decided by the static filter
  std::uint64_t orient_semistatic = 0; // decided by the semi-static filter
  std::uint64_t orient_exact = 0;      // needed exact arithmetic
  std::uint64_t insphere_static = 0;
  std::uint64_t insphere_semistatic = 0;
  std::uint64_t insphere_exact = 0;
  std::uint64_t insphere_perturbed = 0; // exact value was zero; perturbation decided
};
PredicateCounts predicate_counts() noexcept;
void reset_predicate_counts() noexcept;

}  // namespace dt3

#include "predicates_inline.hpp"  // IWYU pragma: export
