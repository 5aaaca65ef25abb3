// test_radix_sort.cpp - the radix sort against std::stable_sort: every size path, key width
// and thread count, with runs of equal keys (stability) and skewed top digits.
#include "order/radix_sort.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace dt3 {
namespace {

KeyedList keys(std::size_t n, int bits, int distinct_bits, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  KeyedList v(n);
  const std::uint64_t mask = bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t k = rng() & mask;
    if (distinct_bits < bits) k &= ~((std::uint64_t{1} << (bits - distinct_bits)) - 1);  // many equal keys
    v[i] = {k, static_cast<std::uint32_t>(i)};
  }
  return v;
}

void expect_sorted_like_stable_sort(KeyedList v, int bits, int threads) {
  std::vector<KeyedIndex> want(v.begin(), v.end());
  std::stable_sort(want.begin(), want.end(), [](const KeyedIndex& a, const KeyedIndex& b) { return a.key < b.key; });
  Runtime rt;
  rt.threads = threads;
  radix_sort(rt, v, bits);
  ASSERT_EQ(v.size(), want.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    ASSERT_EQ(v[i].key, want[i].key) << i;
    ASSERT_EQ(v[i].index, want[i].index) << i;  // equal keys keep their order
  }
}

TEST(RadixSort, MatchesStableSortForEverySizeWidthAndThreadCount) {
  for (std::size_t n : {0, 1, 2, 1000, 65535, 65536, 300001})
    for (int bits : {8, 32, 63})
      for (int threads : {1, 2, 3}) {
        SCOPED_TRACE(testing::Message() << n << " keys of " << bits << " bits, " << threads << " threads");
        expect_sorted_like_stable_sort(keys(n, bits, bits, n + bits), bits, threads);
        expect_sorted_like_stable_sort(keys(n, bits, std::min(bits, 6), n + bits + 1), bits, threads);
      }
}

// All keys in a few top buckets (a cluster): one chunk sorts nearly everything.
TEST(RadixSort, SkewedTopDigit) {
  KeyedList v = keys(200000, 63, 63, 5);
  for (std::size_t i = 0; i < v.size(); ++i) v[i].key = (v[i].key >> 9) | (i % 3 == 0 ? std::uint64_t{1} << 60 : 0);
  expect_sorted_like_stable_sort(v, 63, 2);
}

}  // namespace
}  // namespace dt3
