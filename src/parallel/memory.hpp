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
#include <new>
#include <type_traits>
#include <utility>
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

// Faults in the parts of [p, p + bytes) outside the whole 2 MiB pages it holds (those the
// kernel may back with huge pages; they are left to the first write, often on several
// threads): the 4 KiB pages at its ends, or all of a small array. On the machines measured, a
// first write to a 4 KiB page cost 9.4 us a page (the trap, in a VM), where faulting them in
// with one call cost 0.5 us a page. For memory that is written whole soon after.
inline void populate_small_pages(void* p, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto a = reinterpret_cast<std::uintptr_t>(p), e = a + bytes;
  const std::uintptr_t b = (a + kHuge - 1) & ~(kHuge - 1), f = e & ~(kHuge - 1);
  if (f <= b) return populate_pages(p, bytes);  // no whole huge page inside
  if (b > a) populate_pages(p, b - a);
  if (e > f) populate_pages(reinterpret_cast<void*>(f), e - f);
}

// For an array on huge pages, reserved in [begin, end), that grows from `from` to `to`: the
// 2 MiB page that `to` falls in is advised to 4 KiB pages, so that only its used part
// becomes resident (as a huge page it is faulted in whole: 1.7 MB of the peak of 1M points),
// and the one `from` fell in, if another, gets huge-page advice back (what of it is resident
// already stays in 4 KiB pages). Only whole pages inside the reservation are advised. Advice
// only, like advise_huge_pages().
inline void small_pages_at_end(const void* begin, const void* from, const void* to, const void* end) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto b = reinterpret_cast<std::uintptr_t>(begin), e = reinterpret_cast<std::uintptr_t>(end);
  const auto f = reinterpret_cast<std::uintptr_t>(from), t = reinterpret_cast<std::uintptr_t>(to);
  const std::uintptr_t old_page = f & ~(kHuge - 1), page = t & ~(kHuge - 1);
  auto inside = [&](std::uintptr_t p) { return p >= b && p + kHuge <= e; };
  if (page == old_page) return;
  if ((f & (kHuge - 1)) != 0 && inside(old_page)) madvise(reinterpret_cast<void*>(old_page), kHuge, MADV_HUGEPAGE);
  if ((t & (kHuge - 1)) != 0 && inside(page)) madvise(reinterpret_cast<void*>(page), kHuge, MADV_NOHUGEPAGE);
}

// Makes room for n elements without touching it, on huge pages.
template <class T, class A>
void reserve_huge(std::vector<T, A>& v, std::size_t n) {
  if (n <= v.capacity()) return;
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

// Makes room for n elements on huge pages, as reserve_huge(), and faults in the 4 KiB pages
// of the first n (populate_small_pages()), for an array that is written whole next.
template <class T, class A>
void reserve_populated(std::vector<T, A>& v, std::size_t n) {
  reserve_huge(v, n);
  if (n > v.size()) populate_small_pages(v.data() + v.size(), (n - v.size()) * sizeof(T));
}

// Makes room for n elements of a BigVector that is not alive at the peak, in whole 2 MiB
// pages, so that all of it gets huge pages: faulting memory in 4 KiB pages costs several times
// as much per byte here (an array of 4 MB, one entry per point at 1M points, took 12 ms). The
// tail of the last page may then become resident for nothing.
template <class T, class A>
void reserve_scratch(std::vector<T, A>& v, std::size_t n) {
  constexpr std::size_t kPage = std::size_t{2} << 20;
  const std::size_t bytes = (std::max(n * sizeof(T), kPage) + kPage - 1) / kPage * kPage;
  v.reserve(bytes / sizeof(T));
}

// Grows v to at least n elements filled with `value`; capacity grows by half at least, so a
// run of small growths reallocates rarely.
template <class T, class A>
void grow_to(std::vector<T, A>& v, std::size_t n, const T& value) {
  if (n <= v.size()) return;
  if (n > v.capacity()) reserve_huge(v, std::max(n, v.capacity() + v.capacity() / 2));
  v.resize(n, value);
}

// Room for `extra` more elements: one allocation where push_back would double its way there,
// and still by half at least, so that repeated calls stay amortized.
template <class T, class A>
void reserve_more(std::vector<T, A>& v, std::size_t extra) {
  if (v.size() + extra > v.capacity()) v.reserve(std::max(v.size() + extra, v.capacity() + v.capacity() / 2));
}

// Where a PageAllocator maps its arrays itself. Under AddressSanitizer every array goes
// through operator new instead, so that overflows are still caught.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kMapArrays = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kMapArrays = false;
#else
inline constexpr bool kMapArrays = true;
#endif
#else
inline constexpr bool kMapArrays = true;
#endif
inline constexpr std::size_t kMapMin = std::size_t{1} << 17;   // mapped on its own from here
inline constexpr std::size_t kHugeMin = std::size_t{2} << 20;  // 2 MiB-aligned, huge pages

inline std::size_t mapped_length(std::size_t bytes) { return (bytes + 4095) & ~std::size_t{4095}; }

// A mapping of `bytes` (whole 4 KiB pages; from kHugeMin on, starting on a 2 MiB boundary so
// that all of it but the tail can be huge pages), or operator new below kMapMin.
inline void* map_array(std::size_t bytes) {
  if (!kMapArrays || bytes < kMapMin) return ::operator new(bytes);
  const std::size_t len = mapped_length(bytes);
  const std::size_t slack = bytes >= kHugeMin ? (std::size_t{2} << 20) : 0;
  void* p = mmap(nullptr, len + slack, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  if (slack == 0) return p;
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t b = (a + slack - 1) & ~(slack - 1);
  if (b > a) munmap(p, b - a);
  if (a + slack > b) munmap(reinterpret_cast<void*>(b + len), a + slack - b);
  madvise(reinterpret_cast<void*>(b), len, MADV_HUGEPAGE);
  return reinterpret_cast<void*>(b);
}

inline void unmap_array(void* p, std::size_t bytes) noexcept {
  if (!kMapArrays || bytes < kMapMin) return ::operator delete(p);
  munmap(p, mapped_length(bytes));
}

// The allocator of the big per-point and per-tet arrays (BigVector). Why not malloc: after a
// big block is freed, glibc raises its mmap threshold (up to 32 MiB) and then serves arrays
// of several MiB from its heap, where one freed between live ones stays resident (8 MB of
// the peak at 1M points); and malloc's blocks start anywhere in a 2 MiB page, so an array of
// a few MiB got few huge pages. Each array here is its own mapping, unmapped when freed.
template <class T>
struct PageAllocator {
  using value_type = T;
  PageAllocator() = default;
  template <class U>
  constexpr PageAllocator(const PageAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > SIZE_MAX / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(map_array(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { unmap_array(p, n * sizeof(T)); }
  friend bool operator==(const PageAllocator&, const PageAllocator&) { return true; }
};

template <class T>
using BigVector = std::vector<T, PageAllocator<T>>;

// ... whose resize() leaves new elements uninitialized (default-initialized: trivial types
// get no value), for arrays that are written whole right after, in parallel. Their pages are
// then first touched by the threads that fill them; value-initialized, resize()'s memset had
// faulted them all in on one thread first (1M points: the sort keys, the sort's second buffer
// and the sorted points, 56 MB; set-up 0.083 -> 0.070 s without).
template <class T>
struct FillAllocator : PageAllocator<T> {
  FillAllocator() = default;
  template <class U>
  constexpr FillAllocator(const FillAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  friend bool operator==(const FillAllocator&, const FillAllocator&) { return true; }
};

template <class T>
using FillVector = std::vector<T, FillAllocator<T>>;

}  // namespace dt3
