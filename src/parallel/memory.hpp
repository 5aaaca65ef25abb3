// memory.hpp - big arrays on transparent huge pages, reserved once.
//
// First touch of fresh memory dominates the cost of big arrays on the machines dt3 runs on
// (measured here: several seconds per GiB with 4 KiB pages, a fraction of that with 2 MiB
// pages), and growing a vector by reallocation copies and faults it twice. So the big arrays
// are reserved from the point count up front and advised to use huge pages (the kernel's THP
// mode is usually "madvise") before anything touches them.
#pragma once

#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dt3 {

// Advises the whole 2 MiB pages inside [p, p + bytes) to be huge pages. Advice only: a
// kernel without THP ignores it, and nothing depends on it but speed.
inline void advise_huge_pages(const void* p, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t b = (a + kHuge - 1) & ~(kHuge - 1), e = (a + bytes) & ~(kHuge - 1);
  if (e > b) madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
}

// Faults in [p, p + bytes) now, as a write would (MADV_POPULATE_WRITE, Linux 5.14), so that
// the kernel's page zeroing can run on several threads at once instead of inside one
// thread's first write. Advice only: an older kernel refuses it and the first write faults.
inline void populate_pages(void* p, std::size_t bytes) {
#if defined(__linux__)
  constexpr int kPopulateWrite = 23;  // MADV_POPULATE_WRITE, absent from older headers
  constexpr std::uintptr_t kPage = 4096;
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t b = (a + kPage - 1) & ~(kPage - 1), e = (a + bytes) & ~(kPage - 1);
  if (e > b) madvise(reinterpret_cast<void*>(b), e - b, kPopulateWrite);
#else
  (void)p, (void)bytes;
#endif
}

// Makes room for n elements without touching it, on huge pages.
template <class T, class A>
void reserve_huge(std::vector<T, A>& v, std::size_t n) {
  if (n <= v.capacity()) return;
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

// Grows v to at least n elements filled with `value`; capacity grows by half at least, so a
// run of small growths reallocates rarely.
template <class T, class A>
void grow_to(std::vector<T, A>& v, std::size_t n, const T& value) {
  if (n <= v.size()) return;
  if (n > v.capacity()) reserve_huge(v, std::max(n, v.capacity() + v.capacity() / 2));
  v.resize(n, value);
}

}  // namespace dt3
