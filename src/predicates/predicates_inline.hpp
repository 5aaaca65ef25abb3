// predicates_inline.hpp - inline definitions of the predicates' fast paths. Include
// predicates.hpp, not this file: it is pulled in at the end of predicates.hpp, so every
// translation unit sees the functions declared there as inline (a later inline definition of
// a function first declared without `inline` is allowed). Only the filters live here; the
// exact stage and the perturbation are out of line (predicates.cpp, exact.cpp).
#pragma once

#include <cmath>

#include "counters.hpp"
#include "fp_filters.hpp"
#include "predicates.hpp"

namespace dt3 {
namespace detail {

// Out of line, in predicates.cpp (built with -ffp-contract=off -frounding-math).
Sign orient3d_exact_stage(const double* a, const double* b, const double* c,
                          const double* d) noexcept;
Sign insphere_exact_stage(const double* a, const double* b, const double* c, const double* d,
                          const double* e) noexcept;
// The static filter failed: semi-static filter, then exact.
Sign orient3d_after_static(const double* a, const double* b, const double* c,
                           const double* d) noexcept;
Sign insphere_after_static(const double* a, const double* b, const double* c, const double* d,
                           const double* e) noexcept;
// The exact insphere is zero: decide by the symbolic perturbation.
Sign insphere_perturbed(const double* a, const double* b, const double* c, const double* d,
                        const double* e) noexcept;

}  // namespace detail

inline bool lex_less(const double* p, const double* q) noexcept {
  if (p[0] != q[0]) return p[0] < q[0];
  if (p[1] != q[1]) return p[1] < q[1];
  return p[2] < q[2];
}

inline Sign orient3d(const double* a, const double* b, const double* c,
                     const double* d) noexcept {
  const detail::Eval r = detail::orient_eval(a, b, c, d);
  if (std::fabs(r.det) > detail::mul(detail::kOrientSemiStaticC, r.perm)) [[likely]] {
    detail::bump(detail::Counter::kOrientSemistatic);
    return detail::sign_of(r.det);
  }
  return detail::orient3d_exact_stage(a, b, c, d);
}

inline Sign insphere_exact(const double* a, const double* b, const double* c, const double* d,
                           const double* e) noexcept {
  const detail::Eval r = detail::insphere_eval(a, b, c, d, e);
  if (std::fabs(r.det) > detail::mul(detail::kInsphereSemiStaticC, r.perm)) [[likely]] {
    detail::bump(detail::Counter::kInsphereSemistatic);
    return -detail::sign_of(r.det);
  }
  return detail::insphere_exact_stage(a, b, c, d, e);
}

inline Sign insphere(const double* a, const double* b, const double* c, const double* d,
                     const double* e) noexcept {
  const Sign s = insphere_exact(a, b, c, d, e);
  if (s != Sign::kZero) [[likely]]
    return s;
  return detail::insphere_perturbed(a, b, c, d, e);
}

inline Sign Predicates::orient3d(const double* a, const double* b, const double* c, const double* d,
                                 Tally& tally) const noexcept {
  const double det = detail::orient_eval(a, b, c, d).det;
  if (std::fabs(det) > orient_bound_) [[likely]] {
    ++tally.orient;
    return detail::sign_of(det);
  }
  return detail::orient3d_after_static(a, b, c, d);
}

inline Sign Predicates::orient3d(const double* a, const double* b, const double* c,
                                 const double* d) const noexcept {
  Tally tally;
  const Sign s = orient3d(a, b, c, d, tally);
  detail::bump_by(detail::Counter::kOrientStatic, tally.orient);
  return s;
}

inline Sign Predicates::insphere_exact(const double* a, const double* b, const double* c, const double* d,
                                       const double* e, Tally& tally) const noexcept {
  const double det = detail::insphere_eval(a, b, c, d, e).det;
  if (std::fabs(det) > insphere_bound_) [[likely]] {
    ++tally.insphere;
    return -detail::sign_of(det);
  }
  return detail::insphere_after_static(a, b, c, d, e);
}

inline Sign Predicates::insphere_exact(const double* a, const double* b, const double* c,
                                       const double* d, const double* e) const noexcept {
  Tally tally;
  const Sign s = insphere_exact(a, b, c, d, e, tally);
  detail::bump_by(detail::Counter::kInsphereStatic, tally.insphere);
  return s;
}

inline Sign Predicates::insphere(const double* a, const double* b, const double* c, const double* d,
                                 const double* e, Tally& tally) const noexcept {
  const Sign s = insphere_exact(a, b, c, d, e, tally);
  if (s != Sign::kZero) [[likely]]
    return s;
  return detail::insphere_perturbed(a, b, c, d, e);
}

inline Sign Predicates::insphere(const double* a, const double* b, const double* c,
                                 const double* d, const double* e) const noexcept {
  Tally tally;
  const Sign s = insphere(a, b, c, d, e, tally);
  detail::bump_by(detail::Counter::kInsphereStatic, tally.insphere);
  return s;
}

// Always inlined, so that the tally stays in a register (a call takes its address).
[[gnu::always_inline]] inline void Predicates::insphere_pair(const double* const t0[4], const double* const t1[4],
                                                             const double* e, Sign out[2], Tally& tally) const noexcept {
#if defined(DT3_PRED_PAIRS)
  const detail::Pair det = detail::insphere_det_pair(t0, t1, e);
  const double d[2] = {det[0], det[1]};
  const double* const* t[2] = {t0, t1};
  for (int k = 0; k < 2; ++k) {
    if (std::fabs(d[k]) > insphere_bound_) [[likely]] {
      ++tally.insphere;
      out[k] = -detail::sign_of(d[k]);
    } else {  // the scalar call: its static stage fails on the same bits, then the rest
      out[k] = insphere(t[k][0], t[k][1], t[k][2], t[k][3], e, tally);
    }
  }
#else
  out[0] = insphere(t0[0], t0[1], t0[2], t0[3], e, tally);
  out[1] = insphere(t1[0], t1[1], t1[2], t1[3], e, tally);
#endif
}

inline void Predicates::insphere_pair(const double* const t0[4], const double* const t1[4],
                                      const double* e, Sign out[2]) const noexcept {
  Tally tally;
  insphere_pair(t0, t1, e, out, tally);
  detail::bump_by(detail::Counter::kInsphereStatic, tally.insphere);
}

inline void Predicates::count_static(const Tally& tally) noexcept {
  detail::bump_by(detail::Counter::kOrientStatic, tally.orient);
  detail::bump_by(detail::Counter::kInsphereStatic, tally.insphere);
}

}  // namespace dt3
