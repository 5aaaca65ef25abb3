// radix_sort.cpp - see radix_sort.hpp.
#include "order/radix_sort.hpp"

#include <algorithm>

#include "parallel/memory.hpp"

namespace dt3 {

void radix_sort(const Runtime& rt, KeyedList& items, int key_bits) {
  constexpr int kDigit = 8, kBuckets = 1 << kDigit;
  const std::size_t n = items.size();
  if (n < 2) return;
  const int chunks = (n < 65536 || rt.threads <= 1) ? 1 : rt.threads;
  KeyedList other;
  reserve_huge(other, n);  // fresh 4 KiB pages cost several times the sort itself
  other.resize(n);  // (uninitialized: the first pass's scatter writes all of it)
  std::vector<std::size_t> offset(std::size_t(chunks) * kBuckets);
  auto begin_of = [&](int c) { return n * std::size_t(c) / std::size_t(chunks); };
  for (int shift = 0; shift < key_bits; shift += kDigit) {
#pragma omp parallel for schedule(static, 1) num_threads(chunks)
    for (int c = 0; c < chunks; ++c) {
      std::size_t* count = &offset[std::size_t(c) * kBuckets];
      std::fill(count, count + kBuckets, 0);
      for (std::size_t i = begin_of(c); i < begin_of(c + 1); ++i) ++count[(items[i].key >> shift) & (kBuckets - 1)];
    }
    // Bucket-major, chunk-minor prefix sum: chunk c's share of digit d comes after chunk c-1's.
    std::size_t sum = 0;
    for (int d = 0; d < kBuckets; ++d)
      for (int c = 0; c < chunks; ++c) {
        std::size_t& slot = offset[std::size_t(c) * kBuckets + d];
        std::size_t k = slot;
        slot = sum;
        sum += k;
      }
#pragma omp parallel for schedule(static, 1) num_threads(chunks)
    for (int c = 0; c < chunks; ++c) {
      std::size_t* next = &offset[std::size_t(c) * kBuckets];
      for (std::size_t i = begin_of(c); i < begin_of(c + 1); ++i)
        other[next[(items[i].key >> shift) & (kBuckets - 1)]++] = items[i];
    }
    items.swap(other);
  }
}

}  // namespace dt3
