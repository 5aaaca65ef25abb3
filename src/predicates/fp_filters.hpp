// fp_filters.hpp - the floating-point stage of orient3d and insphere and its error bounds.
// Inline: this is the hot path of the triangulator. Included through predicates.hpp.
//
// Error analysis (all three filters), u = 2^-53, round to nearest:
//  (1) Each operation gives fl(x op y) = (x op y)(1 + d), |d| <= u. That needs a result that
//      is exact or normal. With supported coordinates (0 or 2^-140 <= |x| <= 2^140) every
//      coordinate is a multiple of 2^-192; rounding a multiple of a power of two keeps it one,
//      so every quantity below of degree q is a multiple of 2^(-192 q), q <= 5: it is 0 or at
//      least 2^-960 > 2^-1022 in magnitude (never subnormal), and it is below 2^730.
//  (2) Written as a polynomial in the exact coordinate differences, the computed value is
//      sum_t t * prod_{i in S_t} (1 + d_i): each monomial t collects one factor per rounded
//      difference it contains (a square twice) and one per product or sum above it in the
//      expression tree. If |S_t| <= k for all t, then
//          |computed - exact| <= ((1+u)^k - 1) * P,   P = sum_t |t| (the permanent).
//      Counted below: k = 8 for orient3d, k = 16 for insphere.
//  (3) For the small k, m used here: (1+u)^k - 1 <= k u (1 + k u) and
//      1 / (1-u)^m <= 1 + (m+1) u.
// Semi-static filter (free functions): the computed permanent P^ runs the same tree on
//  absolute values, again <= k roundings per monomial and every term >= 0, so
//  P <= P^ / (1-u)^k. The test is |det^| > fl(c * P^) with fl(c P^) >= c P^ (1-u), sound when
//  c >= ((1+u)^k - 1) / (1-u)^(k+1), which is <= k u (1 + (2k+3) u):
//      orient3d  k = 8:  8u (1 + 19u) <= c = 8u (1 + 32u)
//      insphere  k = 16: 16u (1 + 35u) <= c = 16u (1 + 64u)
// Static filter (class Predicates): for points in the box, every exact difference obeys
//  |dx| <= X = hi_x - lo_x, |dy| <= Y, |dz| <= Z. orient3d's 6 monomials are each one x, one
//  y and one z difference, so P <= 6 XYZ. insphere is a sum over 4 points of a lift (3
//  squares, together <= X^2 + Y^2 + Z^2 =: R^2) times a 3x3 minor (6 monomials <= XYZ), so
//  P <= 24 R^2 XYZ. The bound is computed from X^ = fl(X) >= X (1-u) as
//      orient3d: fl(fl(fl(c X^) Y^) Z^)                (3 roundings per monomial)
//      insphere: fl(c fl(fl(fl(X^ Y^) Z^) R^2^))        (<= 7 roundings per monomial)
//  with R^2^ = fl(fl(fl(X^ X^) + fl(Y^ Y^)) + fl(Z^ Z^)), so it is at least its exact value
//  times (1-u)^(roundings), while XYZ <= X^Y^Z^ / (1-u)^3 and R^2 XYZ <= R^2^XYZ^ / (1-u)^5.
//  Sound when
//      orient3d: c >= 6 ((1+u)^8 - 1) / (1-u)^6   <= 48u (1 + 16u),  c = 48u (1 + 64u)
//      insphere: c >= 24 ((1+u)^16 - 1) / (1-u)^12 <= 384u (1 + 30u), c = 384u (1 + 64u)
//  Extents >= 2^-192 when nonzero keep every bound >= 2^-1005 (normal); a zero extent gives
//  bound 0, which is still sound: then every monomial is 0, so the computed det is 0 too and
//  the strict test fails.
// All constants are exact doubles (a few bits wide), so writing them needs no rounding.
#pragma once

#include <cfloat>
#include <cmath>

#if defined(__FAST_MATH__)
#error "dt3 predicates: -ffast-math breaks the error bounds"
#endif
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0
#error "dt3 predicates: double arithmetic must be evaluated in double (FLT_EVAL_METHOD == 0)"
#endif

// This code is inlined into translation units whatever their flags. A fused multiply-add
// (GCC contracts by default in C++ when the target has FMA) would change the rounding the
// bounds assume, so where FMA may exist each product passes through an empty asm that the
// compiler cannot see into: it can then never fuse the product with the add that uses it.
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#if defined(__FMA__) || defined(__FMA4__)
#define DT3_PRED_OPAQUE(v) __asm__("" : "+x"(v))
#else
#define DT3_PRED_OPAQUE(v) ((void)0)
#endif
#elif defined(__GNUC__) && defined(__aarch64__)
#define DT3_PRED_OPAQUE(v) __asm__("" : "+w"(v))
#elif defined(__GNUC__)
#define DT3_PRED_OPAQUE(v) __asm__("" : "+m"(v))
#else
#define DT3_PRED_OPAQUE(v) ((void)0)
#endif

namespace dt3::detail {

inline constexpr double kUnitRoundoff = 0x1p-53;
inline constexpr double kOrientSemiStaticC = 8 * kUnitRoundoff * (1 + 32 * kUnitRoundoff);
inline constexpr double kInsphereSemiStaticC = 16 * kUnitRoundoff * (1 + 64 * kUnitRoundoff);
inline constexpr double kOrientStaticC = 48 * kUnitRoundoff * (1 + 64 * kUnitRoundoff);
inline constexpr double kInsphereStaticC = 384 * kUnitRoundoff * (1 + 64 * kUnitRoundoff);

// A product that is never fused into a neighbouring addition.
inline double mul(double a, double b) noexcept {
  double p = a * b;
  DT3_PRED_OPAQUE(p);
  return p;
}

// Two doubles in one register (GCC's vector extension; SSE2 on every x86-64), for two
// insphere tests at once (insphere_det_pair).
#if defined(__GNUC__)
#define DT3_PRED_PAIRS 1
using Pair = double __attribute__((vector_size(16)));

inline Pair mul(Pair a, Pair b) noexcept {
  Pair p = a * b;
  DT3_PRED_OPAQUE(p);
  return p;
}
#endif

inline Sign sign_of(double x) noexcept {
  return static_cast<Sign>(static_cast<int>(x > 0) - static_cast<int>(x < 0));
}

struct Eval {
  double det;   // the determinant, rounded
  double perm;  // its permanent, rounded (dead code when the caller ignores it)
};

// det[b-a, c-a, d-a] = ux (vy wz - vz wy) + uy (vz wx - vx wz) + uz (vx wy - vy wx).
// Roundings per monomial: 3 differences, product, minor, product, 2 sums = 8.
inline Eval orient_eval(const double* a, const double* b, const double* c,
                        const double* d) noexcept {
  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  const double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
  const double vywz = mul(vy, wz), vzwy = mul(vz, wy);
  const double vzwx = mul(vz, wx), vxwz = mul(vx, wz);
  const double vxwy = mul(vx, wy), vywx = mul(vy, wx);
  const double det = (mul(ux, vywz - vzwy) + mul(uy, vzwx - vxwz)) + mul(uz, vxwy - vywx);
  const double perm = (mul(std::fabs(ux), std::fabs(vywz) + std::fabs(vzwy)) +
                       mul(std::fabs(uy), std::fabs(vzwx) + std::fabs(vxwz))) +
                      mul(std::fabs(uz), std::fabs(vxwy) + std::fabs(vywx));
  return {det, perm};
}

// insphere_eval's determinant from the twelve differences p - e, on one double or on two lanes
// (insphere_det_pair): one formula, so both give the same bits.
template <class T>
inline T insphere_det_of(T ax, T ay, T az, T bx, T by, T bz, T cx, T cy, T cz, T dx, T dy, T dz) noexcept {
  const T ab = mul(ax, by) - mul(bx, ay), bc = mul(bx, cy) - mul(cx, by);
  const T cd = mul(cx, dy) - mul(dx, cy), da = mul(dx, ay) - mul(ax, dy);
  const T ac = mul(ax, cy) - mul(cx, ay), bd = mul(bx, dy) - mul(dx, by);
  const T abc = (mul(az, bc) - mul(bz, ac)) + mul(cz, ab);
  const T bcd = (mul(bz, cd) - mul(cz, bd)) + mul(dz, bc);
  const T cda = (mul(cz, da) + mul(dz, ac)) + mul(az, cd);
  const T dab = (mul(dz, ab) + mul(az, bd)) + mul(bz, da);
  const T la = (mul(ax, ax) + mul(ay, ay)) + mul(az, az), lb = (mul(bx, bx) + mul(by, by)) + mul(bz, bz);
  const T lc = (mul(cx, cx) + mul(cy, cy)) + mul(cz, cz), ld = (mul(dx, dx) + mul(dy, dy)) + mul(dz, dz);
  return (mul(ld, abc) - mul(lc, dab)) + (mul(lb, cda) - mul(la, bcd));
}

// D = det rows [p - e, |p - e|^2] for p = a, b, c, d; insphere's sign is -sign(D).
// Expanded along the lift column: D = (Ld abc - Lc dab) + (Lb cda - La bcd) with the 3x3
// minors expanded along z over the 2x2 xy-minors. Roundings per monomial: 5 differences,
// 2x2 minor 2, 3x3 minor 3 (product, 2 sums), lift 3 (square, 2 sums), product 1, 2 sums = 16.
inline Eval insphere_eval(const double* a, const double* b, const double* c, const double* d,
                          const double* e) noexcept {
  const double ax = a[0] - e[0], ay = a[1] - e[1], az = a[2] - e[2];
  const double bx = b[0] - e[0], by = b[1] - e[1], bz = b[2] - e[2];
  const double cx = c[0] - e[0], cy = c[1] - e[1], cz = c[2] - e[2];
  const double dx = d[0] - e[0], dy = d[1] - e[1], dz = d[2] - e[2];
  const double axby = mul(ax, by), bxay = mul(bx, ay), bxcy = mul(bx, cy), cxby = mul(cx, by);
  const double cxdy = mul(cx, dy), dxcy = mul(dx, cy), dxay = mul(dx, ay), axdy = mul(ax, dy);
  const double axcy = mul(ax, cy), cxay = mul(cx, ay), bxdy = mul(bx, dy), dxby = mul(dx, by);
  const double det = insphere_det_of(ax, ay, az, bx, by, bz, cx, cy, cz, dx, dy, dz);
  // The permanent's products and lifts are the determinant's again (the compiler computes
  // each once).
  const double la = (mul(ax, ax) + mul(ay, ay)) + mul(az, az);
  const double lb = (mul(bx, bx) + mul(by, by)) + mul(bz, bz);
  const double lc = (mul(cx, cx) + mul(cy, cy)) + mul(cz, cz);
  const double ld = (mul(dx, dx) + mul(dy, dy)) + mul(dz, dz);

  using std::fabs;
  const double p_ab = fabs(axby) + fabs(bxay), p_bc = fabs(bxcy) + fabs(cxby);
  const double p_cd = fabs(cxdy) + fabs(dxcy), p_da = fabs(dxay) + fabs(axdy);
  const double p_ac = fabs(axcy) + fabs(cxay), p_bd = fabs(bxdy) + fabs(dxby);
  const double p_abc = (mul(fabs(az), p_bc) + mul(fabs(bz), p_ac)) + mul(fabs(cz), p_ab);
  const double p_bcd = (mul(fabs(bz), p_cd) + mul(fabs(cz), p_bd)) + mul(fabs(dz), p_bc);
  const double p_cda = (mul(fabs(cz), p_da) + mul(fabs(dz), p_ac)) + mul(fabs(az), p_cd);
  const double p_dab = (mul(fabs(dz), p_ab) + mul(fabs(az), p_bd)) + mul(fabs(bz), p_da);
  const double perm = (mul(ld, p_abc) + mul(lc, p_dab)) + (mul(lb, p_cda) + mul(la, p_bcd));
  return {det, perm};
}

// Two insphere determinants at once, lane k for the tet p[k] = (a, b, c, d) against the one
// point e: insphere_eval's det, the same operations in the same order on two lanes (GCC's
// vector extension; SSE2 on every x86-64), so each lane is bit for bit the double that
// insphere_eval gives for that tet, and the static filter's bound holds for it unchanged.
#if defined(DT3_PRED_PAIRS)
inline Pair insphere_det_pair(const double* const p0[4], const double* const p1[4], const double* e) noexcept {
  const Pair ex = {e[0], e[0]}, ey = {e[1], e[1]}, ez = {e[2], e[2]};
  auto lanes = [&](int i, int c) { return Pair{p0[i][c], p1[i][c]}; };
  return insphere_det_of(lanes(0, 0) - ex, lanes(0, 1) - ey, lanes(0, 2) - ez, lanes(1, 0) - ex, lanes(1, 1) - ey,
                         lanes(1, 2) - ez, lanes(2, 0) - ex, lanes(2, 1) - ey, lanes(2, 2) - ez, lanes(3, 0) - ex,
                         lanes(3, 1) - ey, lanes(3, 2) - ez);
}
#endif

}  // namespace dt3::detail
