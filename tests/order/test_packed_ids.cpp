// Tests of order/packed_ids.hpp: ids read back as written for every width, across word
// boundaries, at the bounds' edges.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "order/packed_ids.hpp"

namespace dt3 {
namespace {

TEST(PackedIds, WidthIsTheFewestBitsThatHoldTheBound) {
  PackedIds ids;
  const std::pair<std::uint64_t, int> cases[] = {{1, 1}, {2, 1}, {3, 2}, {4, 2}, {5, 3}, {1000000, 20},
                                                 {1048576, 20}, {1048577, 21}, {std::uint64_t{1} << 32, 32}};
  for (auto [bound, bits] : cases) {
    ids.reset(4, bound);
    EXPECT_EQ(ids.bits(), bits) << bound;
  }
}

// Every width from 1 to 32, with ids that fill it (all ones, the bound less one) and ids
// that straddle word boundaries (at widths that do not divide 64, most of them do).
TEST(PackedIds, ReadsBackWhatWasWrittenAtEveryWidth) {
  for (int bits = 1; bits <= 32; ++bits) {
    const std::uint64_t bound = std::uint64_t{1} << bits;
    const std::size_t n = 300;
    PackedIds ids;
    ids.reset(n, bound);
    ASSERT_EQ(ids.bits(), bits);
    std::vector<std::uint32_t> want(n);
    std::uint64_t x = 0x9E3779B97F4A7C15ull;
    for (std::size_t i = 0; i < n; ++i) {
      x ^= x << 13, x ^= x >> 7, x ^= x << 17;
      want[i] = i % 7 == 0 ? static_cast<std::uint32_t>(bound - 1) : static_cast<std::uint32_t>(x % bound);
      ids.push_back(want[i]);
      ASSERT_EQ(ids.back(), want[i]) << bits << " bits, id " << i;
    }
    ASSERT_EQ(ids.size(), n);
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(ids[i], want[i]) << bits << " bits, id " << i;
  }
}

TEST(PackedIds, ResetEmptiesAndSwapExchanges) {
  PackedIds a, b;
  a.reset(3, 8);
  a.push_back(7), a.push_back(0), a.push_back(5);
  b.reset(1, 1u << 20);
  b.push_back(123456);
  a.swap(b);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0], 123456u);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[2], 5u);
  b.reset(2, 8);  // empty again, and the old ids are gone
  EXPECT_TRUE(b.empty());
  b.push_back(1);
  EXPECT_EQ(b[0], 1u);
}

}  // namespace
}  // namespace dt3
