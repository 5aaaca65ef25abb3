// test_hilbert.cpp - the table-driven Hilbert index against Skilling's transform, and the
// property the insertion order relies on: consecutive indices are neighbouring cells.
#include "order/hilbert.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <random>
#include <vector>

namespace dt3 {
namespace {

TEST(Hilbert, TableAgreesWithSkillingsTransform) {
  std::mt19937_64 rng(7);
  const std::uint32_t top = (1u << 21) - 1;
  const std::uint32_t corners[] = {0, 1, 2, top - 1, top, 1u << 20, (1u << 20) - 1};
  for (auto x : corners)
    for (auto y : corners)
      for (auto z : corners) ASSERT_EQ(hilbert_index(x, y, z), hilbert_reference(x, y, z)) << x << " " << y << " " << z;
  for (int i = 0; i < 200000; ++i) {
    const auto x = static_cast<std::uint32_t>(rng() & top), y = static_cast<std::uint32_t>(rng() & top),
               z = static_cast<std::uint32_t>(rng() & top);
    ASSERT_EQ(hilbert_index(x, y, z), hilbert_reference(x, y, z)) << x << " " << y << " " << z;
  }
}

// The cube [0, 16)^3 holds indices 0 .. 4095 (the curve starts at the origin), each once, and
// each index's cell shares a face with the next one's.
TEST(Hilbert, ConsecutiveIndicesAreFaceNeighbours) {
  constexpr std::uint32_t kSide = 16;
  std::vector<std::array<int, 3>> at(kSide * kSide * kSide, {-1, -1, -1});
  for (std::uint32_t x = 0; x < kSide; ++x)
    for (std::uint32_t y = 0; y < kSide; ++y)
      for (std::uint32_t z = 0; z < kSide; ++z) {
        const std::uint64_t h = hilbert_index(x, y, z);
        ASSERT_LT(h, at.size());
        ASSERT_EQ(at[h][0], -1) << "index " << h << " twice";
        at[h] = {int(x), int(y), int(z)};
      }
  for (std::size_t h = 0; h + 1 < at.size(); ++h) {
    const int d = std::abs(at[h][0] - at[h + 1][0]) + std::abs(at[h][1] - at[h + 1][1]) +
                  std::abs(at[h][2] - at[h + 1][2]);
    ASSERT_EQ(d, 1) << "between indices " << h << " and " << h + 1;
  }
}

// The insertion order's key: the Hilbert index above the lowest 10 levels, a Morton code below.
TEST(Hilbert, CurveKeyIsHilbertAboveMortonBelow) {
  std::mt19937_64 rng(11);
  const std::uint32_t top = (1u << 21) - 1;
  for (int i = 0; i < 100000; ++i) {
    const auto x = static_cast<std::uint32_t>(rng() & top), y = static_cast<std::uint32_t>(rng() & top),
               z = static_cast<std::uint32_t>(rng() & top);
    const std::uint64_t key = curve_key(x, y, z);
    ASSERT_EQ(key >> 30, hilbert_index(x, y, z) >> 30);
    for (int b = 0; b < 10; ++b) {
      ASSERT_EQ((key >> (3 * b + 2)) & 1, (x >> b) & 1);
      ASSERT_EQ((key >> (3 * b + 1)) & 1, (y >> b) & 1);
      ASSERT_EQ((key >> (3 * b)) & 1, (z >> b) & 1);
    }
  }
}

}  // namespace
}  // namespace dt3
