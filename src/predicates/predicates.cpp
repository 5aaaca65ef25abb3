// predicates.cpp - the out-of-line parts of predicates.hpp: range checks, the static filter's
// bounds, the slow-path entry points behind the inline filters, and the perturbation.
#include "predicates/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "predicates/exact_stage.hpp"

namespace dt3 {

namespace {
// Without short-circuits, so that a loop over it has no exit inside and vectorizes.
inline bool in_range(double x) noexcept {
  const double m = std::fabs(x);  // NaN fails every comparison below
  return (x == 0) | ((m >= kMinMagnitude) & (m <= kMaxMagnitude));
}
}  // namespace

bool coordinate_in_range(double x) noexcept { return in_range(x); }

// In blocks without an exit inside (so that the compiler can vectorize the test), and only
// a failing block looked at element by element: at 1M points 4.7-5.5 ms with a branch per
// coordinate, 3.1 ms so.
std::size_t first_unsupported_coordinate(const double* xyz, std::size_t n) noexcept {
  constexpr std::size_t kBlock = 512;
  const std::size_t total = 3 * n;
  for (std::size_t b = 0; b < total; b += kBlock) {
    const std::size_t e = std::min(total, b + kBlock);
    bool ok = true;
    for (std::size_t i = b; i < e; ++i) ok &= in_range(xyz[i]);
    if (!ok)
      for (std::size_t i = b; i < e; ++i)
        if (!in_range(xyz[i])) return i;
  }
  return SIZE_MAX;
}

// The bounds' derivation is in fp_filters.hpp. The extents are rounded differences; each
// product below is one of the roundings counted there.
Predicates::Predicates(const double lo[3], const double hi[3]) noexcept {
  if (lo == nullptr || hi == nullptr) {
    // No box: the static test never passes and every call takes the semi-static filter.
    orient_bound_ = insphere_bound_ = std::numeric_limits<double>::infinity();
    return;
  }
  const double x = hi[0] - lo[0], y = hi[1] - lo[1], z = hi[2] - lo[2];
  orient_bound_ = detail::mul(detail::mul(detail::mul(detail::kOrientStaticC, x), y), z);
  const double r2 = (detail::mul(x, x) + detail::mul(y, y)) + detail::mul(z, z);
  const double xyz = detail::mul(detail::mul(x, y), z);
  insphere_bound_ = detail::mul(detail::kInsphereStaticC, detail::mul(xyz, r2));
}

namespace detail {

Sign orient3d_exact_stage(const double* a, const double* b, const double* c,
                          const double* d) noexcept {
  bump(Counter::kOrientExact);
  return orient3d_exact_sign(a, b, c, d);
}

Sign insphere_exact_stage(const double* a, const double* b, const double* c, const double* d,
                          const double* e) noexcept {
  bump(Counter::kInsphereExact);
  return insphere_exact_sign(a, b, c, d, e);
}

Sign orient3d_after_static(const double* a, const double* b, const double* c,
                           const double* d) noexcept {
  return dt3::orient3d(a, b, c, d);
}

Sign insphere_after_static(const double* a, const double* b, const double* c, const double* d,
                           const double* e) noexcept {
  return dt3::insphere_exact(a, b, c, d, e);
}

// Raising the lift of point p by eps^k adds eps^k times p's cofactor in the lifted 5x5
// determinant, and that cofactor is (up to the sign fixed by p's slot) orient3d of the tet
// with p's slot taken by e. The largest point has the largest raise, so the cofactors are
// examined from the largest point down and the first nonzero one decides. e's own cofactor is
// orient3d(a,b,c,d) > 0, and raising e lifts it above the sphere: outside.
Sign insphere_perturbed(const double* a, const double* b, const double* c, const double* d,
                        const double* e) noexcept {
  bump(Counter::kInspherePerturbed);
  const double* p[5] = {a, b, c, d, e};
  int order[5] = {0, 1, 2, 3, 4};
  for (int i = 1; i < 5; ++i)  // insertion sort by lex_less, ascending
    for (int j = i; j > 0 && lex_less(p[order[j]], p[order[j - 1]]); --j)
      std::swap(order[j], order[j - 1]);
  for (int k = 4; k >= 0; --k) {
    const int slot = order[k];
    if (slot == 4) break;
    const double* q[4] = {a, b, c, d};
    q[slot] = e;
    const Sign o = dt3::orient3d(q[0], q[1], q[2], q[3]);
    if (o != Sign::kZero) return o;
  }
  return Sign::kNegative;
}

}  // namespace detail
}  // namespace dt3
