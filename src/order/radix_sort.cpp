// radix_sort.cpp - see radix_sort.hpp.
//
// Big inputs go by the top digit first (one pass over memory into 256 buckets), then each
// bucket by the other digits from the lowest up, while it is in cache: 1M keys of 63 bits
// made eight passes over 16 MB each before (the set-up's sort took about 30 ms with 2 threads).
#include "order/radix_sort.hpp"

#include <algorithm>
#include <cstring>

#include "parallel/memory.hpp"

namespace dt3 {

namespace {

constexpr int kDigit = 8, kBuckets = 1 << kDigit;

// Stable LSD passes over digits [0, shift_end) of a[0, n), with b[0, n) as the other buffer.
// Returns the buffer that holds the result.
KeyedIndex* lsd(KeyedIndex* a, KeyedIndex* b, std::size_t n, int shift_end) {
  std::size_t count[kBuckets];
  for (int shift = 0; shift < shift_end; shift += kDigit) {
    std::fill(count, count + kBuckets, 0);
    for (std::size_t i = 0; i < n; ++i) ++count[(a[i].key >> shift) & (kBuckets - 1)];
    std::size_t sum = 0;
    for (std::size_t& c : count) {
      const std::size_t k = c;
      c = sum;
      sum += k;
    }
    for (std::size_t i = 0; i < n; ++i) b[count[(a[i].key >> shift) & (kBuckets - 1)]++] = a[i];
    std::swap(a, b);
  }
  return a;
}

}  // namespace

void radix_sort(const Runtime& rt, KeyedList& items, int key_bits) {
  const std::size_t n = items.size();
  if (n < 2) return;
  if (n < 65536 || key_bits <= kDigit) {
    KeyedList other(n);
    if (lsd(items.data(), other.data(), n, key_bits) != items.data()) items.swap(other);
    return;
  }
  // The top digit: chunk c's keys of each digit go after chunk c-1's (stable), by counts per
  // chunk in a bucket-major prefix sum; the same for any thread count.
  const int top = ((key_bits - 1) / kDigit) * kDigit;  // the top digit's shift
  const std::uint64_t top_mask = (std::uint64_t{1} << (key_bits - top)) - 1;
  const int chunks = rt.threads <= 1 ? 1 : rt.threads;
  KeyedList other;
  reserve_scratch(other, n);  // fresh 4 KiB pages cost several times the sort itself
  other.resize(n);  // (uninitialized: the scatter writes all of it)
  std::vector<std::size_t> offset(std::size_t(chunks) * kBuckets);
  auto begin_of = [&](int c) { return n * std::size_t(c) / std::size_t(chunks); };
  parallel_tasks(rt, chunks, [&](int c) {
    std::size_t* count = &offset[std::size_t(c) * kBuckets];
    for (std::size_t i = begin_of(c); i < begin_of(c + 1); ++i) ++count[(items[i].key >> top) & top_mask];
  });
  std::vector<std::size_t> bucket(kBuckets + 1, 0);
  std::size_t sum = 0;
  for (int d = 0; d < kBuckets; ++d) {
    bucket[d] = sum;
    for (int c = 0; c < chunks; ++c) {
      std::size_t& slot = offset[std::size_t(c) * kBuckets + d];
      const std::size_t k = slot;
      slot = sum;
      sum += k;
    }
  }
  bucket[kBuckets] = n;
  parallel_tasks(rt, chunks, [&](int c) {
    std::size_t* next = &offset[std::size_t(c) * kBuckets];
    for (std::size_t i = begin_of(c); i < begin_of(c + 1); ++i)
      other[next[(items[i].key >> top) & top_mask]++] = items[i];
  });
  // Each bucket by the lower digits, items' part of it as the other buffer (the passes end
  // in items when their number is odd, else the bucket is copied back); chunk c takes the
  // buckets that begin in its share of the items.
  parallel_tasks(rt, chunks, [&](int c) {
    for (int d = 0; d < kBuckets; ++d) {
      const std::size_t lo = bucket[d], len = bucket[d + 1] - lo;
      if (len == 0 || lo < begin_of(c) || lo >= begin_of(c + 1)) continue;
      KeyedIndex* done = lsd(other.data() + lo, items.data() + lo, len, top);
      if (done != items.data() + lo) std::memcpy(items.data() + lo, done, len * sizeof(KeyedIndex));
    }
  });
}

}  // namespace dt3
