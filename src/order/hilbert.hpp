// hilbert.hpp - the 3D Hilbert index of a point of a 2^21 grid, for the insertion order.
//
// Why Hilbert and not Morton: consecutive cells of a Hilbert curve always share a face, while
// a Morton curve jumps at every carry. The insertion walks from the last inserted point to the
// next one in curve order, so jumps are paid as walk steps and cache misses: at 1M uniform
// points the walks took 11% fewer orientation tests on the Hilbert order, and the run was 5%
// shorter (the paper's other distributions: 3.5-7%).
//
// The curve is Skilling's ("Programming the Hilbert curve", AIP Conf. Proc. 707, 2004): his
// transform runs from the top bit down and, at each level, only swaps and inverts the
// coordinates' lower bits, depending on that level's bits; the Gray coding after it is per
// level too, plus a parity carried down. So the index is a walk through a small automaton,
// one step per level: the state is which axis each transformed coordinate reads, which of them
// are inverted, and the parity; each step reads the level's three bits (an octant) and gives
// three bits of the index and the next state. hilbert_reference() is the transform itself,
// for the tests.
#pragma once

#include <array>
#include <cstdint>

namespace dt3 {

namespace hilbert_detail {

inline constexpr int kLevels = 21;

// A state: perm[i] = the input axis that transformed coordinate i reads, flip = the bits
// inverted (bit i for coordinate i), parity = the Gray coding's carried bit.
struct State {
  int perm[3];
  int flip;
  int parity;
};

constexpr int state_code(const State& s) {  // perm as one of 6, then flip, then parity
  const int p = s.perm[0] * 2 + (s.perm[1] > s.perm[2] ? 1 : 0);
  return (p * 8 + s.flip) * 2 + s.parity;
}

constexpr State state_of(int code) {
  State s{};
  s.parity = code & 1;
  s.flip = (code >> 1) & 7;
  const int p = code >> 4;
  s.perm[0] = p / 2;
  const int a = s.perm[0] == 0 ? 1 : 0, b = s.perm[0] == 2 ? 1 : 2;
  s.perm[1] = (p & 1) ? b : a;
  s.perm[2] = (p & 1) ? a : b;
  return s;
}

inline constexpr int kStates = 6 * 8 * 2;

// step[state][octant] = (three index bits) | (next state << 3); octant = x << 2 | y << 1 | z.
struct Table {
  std::array<std::array<std::uint16_t, 8>, kStates> step{};
};

constexpr Table make_table() {
  Table t{};
  for (int code = 0; code < kStates; ++code) {
    const State s = state_of(code);
    for (int oct = 0; oct < 8; ++oct) {
      const int in[3] = {(oct >> 2) & 1, (oct >> 1) & 1, oct & 1};
      int bit[3];  // this level's bits as the transform sees them
      for (int i = 0; i < 3; ++i) bit[i] = in[s.perm[i]] ^ ((s.flip >> i) & 1);
      // The transform's step at this level, on the lower bits: coordinate i's bit set inverts
      // coordinate 0's lower bits, else coordinate 0 and i exchange their lower bits.
      State n = s;
      for (int i = 0; i < 3; ++i) {
        if (bit[i]) {
          n.flip ^= 1;
        } else if (i != 0) {
          const int p0 = n.perm[0], f0 = n.flip & 1, fi = (n.flip >> i) & 1;
          n.perm[0] = n.perm[i], n.perm[i] = p0;
          n.flip = (n.flip & ~(1 | (1 << i))) | fi | (f0 << i);
        }
      }
      // Gray coding: x1 ^= x0, x2 ^= x1; then every coordinate is inverted by the parity of
      // the coded x2 over the levels above.
      const int g0 = bit[0], g1 = bit[1] ^ g0, g2 = bit[2] ^ g1;
      const int par = s.parity;
      const int digit = ((g0 ^ par) << 2) | ((g1 ^ par) << 1) | (g2 ^ par);
      n.parity = par ^ g2;
      t.step[code][oct] = static_cast<std::uint16_t>(digit | state_code(n) << 3);
    }
  }
  return t;
}

inline constexpr Table kTable = make_table();
inline constexpr int kStart = state_code(State{{0, 1, 2}, 0, 0});

// Two levels per step (half as many dependent lookups: at 1M points the keys took 0.02 s
// longer than Morton codes with one level per step): pair[state][octant above << 3 | octant
// below] = (six index bits) | (next state << 6).
struct PairTable {
  std::array<std::array<std::uint16_t, 64>, kStates> step{};
};

constexpr PairTable make_pair_table() {
  PairTable t{};
  for (int code = 0; code < kStates; ++code)
    for (int hi = 0; hi < 8; ++hi) {
      const int e = kTable.step[code][hi];
      for (int lo = 0; lo < 8; ++lo) {
        const int f = kTable.step[e >> 3][lo];
        t.step[code][hi << 3 | lo] = static_cast<std::uint16_t>(((e & 7) << 3 | (f & 7)) | (f >> 3) << 6);
      }
    }
  return t;
}

inline constexpr PairTable kPairTable = make_pair_table();

// Bits b + 1 and b of x, y and z as two octants (above << 3 | below).
inline unsigned two_octants(std::uint32_t x, std::uint32_t y, std::uint32_t z, int b) {
  const unsigned xs = (x >> b) & 3, ys = (y >> b) & 3, zs = (z >> b) & 3;
  return (xs & 2) << 4 | (ys & 2) << 3 | (zs & 2) << 2 | (xs & 1) << 2 | (ys & 1) << 1 | (zs & 1);
}

}  // namespace hilbert_detail

// Every third bit of the low 21 bits of x.
inline std::uint64_t spread_bits3(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

// The Hilbert index of levels [stop, 21) of grid point (x, y, z) (each below 2^21), three
// bits per level; 21 - stop must be odd (one level alone, then pairs).
inline std::uint64_t hilbert_top(std::uint32_t x, std::uint32_t y, std::uint32_t z, int stop) {
  using namespace hilbert_detail;
  const unsigned oct = ((x >> 20) & 1) << 2 | ((y >> 20) & 1) << 1 | ((z >> 20) & 1);
  const unsigned e = kTable.step[static_cast<std::size_t>(kStart)][oct];
  std::uint64_t key = e & 7;
  unsigned state = e >> 3;
  for (int b = kLevels - 3; b >= stop; b -= 2) {
    const unsigned f = kPairTable.step[state][two_octants(x, y, z, b)];
    key = key << 6 | (f & 63);
    state = f >> 6;
  }
  return key;
}

// The Hilbert index (63 bits) of grid point (x, y, z), each below 2^21.
inline std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return hilbert_top(x, y, z, 0);
}

// The sort key of the insertion order: the Hilbert index of the top 11 levels (cells of
// 2^-11 of the box, below the spacing of 10M uniform points), then the Morton code of the
// lower 10 levels inside each cell (half the table lookups; 1M uniform points: 0.3% more
// orientation tests than with the whole Hilbert index, set-up 5 ms shorter). Distinct grid
// points get distinct keys.
inline std::uint64_t curve_key(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  constexpr int kLow = 10;
  constexpr std::uint32_t kLowMask = (1u << kLow) - 1;
  return hilbert_top(x, y, z, kLow) << (3 * kLow) | spread_bits3(x & kLowMask) << 2 |
         spread_bits3(y & kLowMask) << 1 | spread_bits3(z & kLowMask);
}

// Skilling's transform itself (axes to transpose, then the bits interleaved), 21 bits each:
// slow, the reference the tests hold hilbert_index() to.
inline std::uint64_t hilbert_reference(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  std::uint32_t X[3] = {x, y, z};
  for (std::uint32_t q = 1u << (hilbert_detail::kLevels - 1); q > 1; q >>= 1) {
    const std::uint32_t p = q - 1;
    for (int i = 0; i < 3; ++i) {
      if (X[i] & q) {
        X[0] ^= p;
      } else {
        const std::uint32_t t = (X[0] ^ X[i]) & p;
        X[0] ^= t, X[i] ^= t;
      }
    }
  }
  X[1] ^= X[0], X[2] ^= X[1];
  std::uint32_t t = 0;
  for (std::uint32_t q = 1u << (hilbert_detail::kLevels - 1); q > 1; q >>= 1)
    if (X[2] & q) t ^= q - 1;
  for (auto& c : X) c ^= t;
  std::uint64_t key = 0;
  for (int b = hilbert_detail::kLevels - 1; b >= 0; --b)
    for (int i = 0; i < 3; ++i) key = key << 1 | ((X[i] >> b) & 1);
  return key;
}

}  // namespace dt3
