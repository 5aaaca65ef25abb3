// counters.hpp - per-thread predicate statistics (PredicateCounts), cheap enough for the hot
// path. Included through predicates.hpp.
//
// Each thread owns a block of counters in thread-local storage. Its owner bumps them with a
// relaxed load and store (plain mov/add/mov, no locked instruction): only the owner writes
// while predicates run, and the atomics make the occasional cross-thread read from
// predicate_counts() well defined (and quiet under ThreadSanitizer). A thread's first bump
// links its block into a global registry (counters.cpp); at thread exit the block's counts are
// folded into a global total, so predicate_counts() also covers threads that have ended.
#pragma once

#include <atomic>
#include <cstdint>

namespace dt3::detail {

enum class Counter : int {
  kOrientStatic,
  kOrientSemistatic,
  kOrientExact,
  kInsphereStatic,
  kInsphereSemistatic,
  kInsphereExact,
  kInspherePerturbed,
  kCount
};
inline constexpr int kCounterCount = static_cast<int>(Counter::kCount);

struct ThreadCounters {
  std::atomic<std::uint64_t> value[kCounterCount];
  bool registered;  // touched by the owning thread only
};

// Constant-initialized and trivially destructible, so access needs no guard or wrapper call.
// initial-exec: one TLS-relative load even in -fPIC code (no __tls_get_addr call); dt3 is
// linked into executables or loaded with them, not dlopen'ed late.
#if defined(__GNUC__)
inline constinit thread_local ThreadCounters tl_counters
    __attribute__((tls_model("initial-exec"))) = {};
#else
inline constinit thread_local ThreadCounters tl_counters = {};
#endif

// Links this thread's block into the registry (once per thread).
void register_thread_counters() noexcept;

inline void bump_by(Counter c, std::uint64_t n) noexcept {
  ThreadCounters& t = tl_counters;
  if (!t.registered) [[unlikely]]
    register_thread_counters();
  std::atomic<std::uint64_t>& v = t.value[static_cast<int>(c)];
  v.store(v.load(std::memory_order_relaxed) + n, std::memory_order_relaxed);
}
inline void bump(Counter c) noexcept { bump_by(c, 1); }

}  // namespace dt3::detail
