// parallel.hpp - the runtime seam: parallel-for, prefix sum and compaction over OpenMP.
//
// Kernels never call OpenMP themselves; they are per-element functions handed to these
// drivers, so a GPU or distributed backend can later drive the same kernels. Every driver is
// deterministic: results (including the order of compacted output) do not depend on the
// thread count.
#pragma once

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <mutex>
#include <vector>

namespace dt3 {

// Threads every driver uses; set once per triangulation.
struct Runtime {
  int threads = 1;
};

// An exception may not leave an OpenMP region (the runtime would terminate the process), so
// the drivers catch one inside (the first is kept), finish the loop, and rethrow it after:
// an allocation failure on a worker thread becomes the same clear error as on the caller's.
class FirstException {
 public:
  template <class F>
  void run(F&& f) noexcept {
    try {
      f();
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!first_) first_ = std::current_exception();
    }
  }
  void rethrow() const {
    if (first_) std::rethrow_exception(first_);
  }
  bool failed() {
    std::lock_guard<std::mutex> lock(mutex_);
    return first_ != nullptr;
  }

 private:
  std::mutex mutex_;
  std::exception_ptr first_;
};

namespace detail {
// f(i) for i < n, on rt.threads threads from `min_items` items on (else on this one), handed
// out `chunk` items at a time to whichever thread is free: the cores of the machine measured
// did not always run at one speed (one took a fifth longer per point than the other for a
// whole run), and with even shares the faster waited for the slower at every loop's end.
template <class F>
void run_items(const Runtime& rt, std::size_t n, std::size_t min_items, std::size_t chunk, F&& f) {
  if (n < min_items || rt.threads <= 1) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  FirstException failure;
#pragma omp parallel for schedule(dynamic, chunk) num_threads(rt.threads)
  for (std::size_t i = 0; i < n; ++i) failure.run([&] { f(i); });
  failure.rethrow();
}
}  // namespace detail

// f(i) for i < n, for small items: fewer than 2048 run on this thread.
template <class F>
void parallel_for(const Runtime& rt, std::size_t n, F&& f) {
  // 16 chunks per thread, of 1024 items or more (a chunk costs a shared counter's update)
  const std::size_t chunk = std::max<std::size_t>(1024, n / (16 * static_cast<std::size_t>(std::max(1, rt.threads))));
  detail::run_items(rt, n, 2048, chunk, f);
}

// f(i) for i < n where each item is a block of work (a huge page to fault in, thousands of
// elements): parallel from two items on. parallel_for() keeps loops of fewer than 2048 items
// on one thread, which served blocks of 2 MiB badly: the page zeroing of the mesh's biggest
// growth (95 pages at 1M points, a tenth of the run's samples) ran on one thread.
template <class F>
void parallel_blocks(const Runtime& rt, std::size_t n, F&& f) {
  detail::run_items(rt, n, 2, 1, f);
}

// Runs task(k) for k < tasks, each on its own thread (for work split into one part per
// thread, e.g. spatial ranges).
template <class F>
void parallel_tasks(const Runtime& rt, int tasks, F&& task) {
  if (tasks <= 1 || rt.threads <= 1) {
    for (int k = 0; k < tasks; ++k) task(k);
    return;
  }
  FirstException failure;
#pragma omp parallel for schedule(static, 1) num_threads(tasks)
  for (int k = 0; k < tasks; ++k) failure.run([&] { task(k); });
  failure.rethrow();
}

// Runs first(k) for k < tasks, each on its own thread, then between() on one of them, then
// second(k) on the same threads as first(k): a thread keeps its task and, unless the kernel
// moves it, its core, so what first(k) measured of its core's speed holds for second(k) (two
// parallel_tasks() calls did not: between them the threads often changed cores). With a team
// short of `tasks` threads (a nested region, a thread limit), all of it on this thread, in
// that order. Nothing runs after a step that threw.
template <class F, class G, class H>
void parallel_two_steps(const Runtime& rt, int tasks, F&& first, G&& between, H&& second) {
  int team = 1;
  FirstException failure;
  if (tasks > 1 && rt.threads > 1) {
#pragma omp parallel num_threads(tasks)
    {
#pragma omp single
      team = omp_get_num_threads();
      if (team == tasks) {
        const int k = omp_get_thread_num();
        failure.run([&] { first(k); });
#pragma omp barrier
#pragma omp single
        if (!failure.failed()) failure.run([&] { between(); });
        if (!failure.failed()) failure.run([&] { second(k); });
      }
    }
  }
  if (team != tasks) {
    for (int k = 0; k < tasks && !failure.failed(); ++k) failure.run([&] { first(k); });
    if (!failure.failed()) failure.run([&] { between(); });
    for (int k = 0; k < tasks && !failure.failed(); ++k) failure.run([&] { second(k); });
  }
  failure.rethrow();
}

// Exclusive prefix sum of count(i) for i < n into offsets[0..n]; returns the total.
template <class Count>
std::size_t exclusive_scan(const Runtime& rt, std::size_t n, Count&& count,
                           std::vector<std::uint32_t>& offsets) {
  offsets.resize(n + 1);
  const int chunks = (n < 65536 || rt.threads <= 1) ? 1 : rt.threads;
  std::vector<std::size_t> chunk_sum(chunks + 1, 0);
  auto begin_of = [&](int c) { return n * c / chunks; };
#pragma omp parallel for schedule(static, 1) num_threads(chunks)
  for (int c = 0; c < chunks; ++c) {
    std::size_t s = 0;
    for (std::size_t i = begin_of(c); i < begin_of(c + 1); ++i) {
      offsets[i] = static_cast<std::uint32_t>(s);
      s += count(i);
    }
    chunk_sum[c + 1] = s;
  }
  for (int c = 0; c < chunks; ++c) chunk_sum[c + 1] += chunk_sum[c];
#pragma omp parallel for schedule(static, 1) num_threads(chunks)
  for (int c = 0; c < chunks; ++c)
    for (std::size_t i = begin_of(c); i < begin_of(c + 1); ++i)
      offsets[i] += static_cast<std::uint32_t>(chunk_sum[c]);
  offsets[n] = static_cast<std::uint32_t>(chunk_sum[chunks]);
  return chunk_sum[chunks];
}

// Appends value(i) for every i < n with keep(i) to out, in index order.
template <class Out, class Keep, class Value>
void compact(const Runtime& rt, std::size_t n, Keep&& keep, Value&& value, Out& out,
             std::vector<std::uint32_t>& scratch) {
  std::size_t total = exclusive_scan(rt, n, [&](std::size_t i) { return keep(i) ? 1u : 0u; }, scratch);
  std::size_t base = out.size();
  out.resize(base + total);
  parallel_for(rt, n, [&](std::size_t i) {
    if (scratch[i + 1] != scratch[i]) out[base + scratch[i]] = value(i);
  });
}

// Lock-free max on a 64-bit word (no std::atomic_ref::fetch_max before C++26).
inline void atomic_max(std::uint64_t& word, std::uint64_t value) {
  std::atomic_ref<std::uint64_t> a(word);
  std::uint64_t cur = a.load(std::memory_order_relaxed);
  while (cur < value && !a.compare_exchange_weak(cur, value, std::memory_order_relaxed)) {
  }
}

template <class Word>
inline void atomic_min(Word& word, Word value) {
  std::atomic_ref<Word> a(word);
  Word cur = a.load(std::memory_order_relaxed);
  while (cur > value && !a.compare_exchange_weak(cur, value, std::memory_order_relaxed)) {
  }
}

}  // namespace dt3
