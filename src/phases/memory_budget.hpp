// memory_budget.hpp - the resource checks triangulate() makes before it allocates anything:
// the point count against the 32-bit vertex ids, and the estimated peak memory against what
// the machine, the cgroup and the address-space limit leave; allocation failures past those
// checks become dt3::Error(kResources) instead of escaping as std::bad_alloc.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "dt3/triangulate.hpp"

namespace dt3 {

// Peak resident bytes of a triangulation, measured with `dt3 triangulate --stats -`
// (peak_rss_bytes, uniform points, 2 threads), since the big arrays are reserved once from
// the point count: 200K points 506 B/point, 1M 447, 1.4M 440, 10M 399 (bench/RESULTS.md,
// since the output reuses the mesh buffer; 760-770 before). The constant is about 1.3x those, so the check
// refuses only what would really not fit. It is the one place to change when the footprint
// shrinks.
inline constexpr std::size_t kPeakBytesPerPoint = 680;
inline constexpr std::size_t kPeakBytesFixed = std::size_t{64} << 20;  // runtime, thread pools
// Under an address-space limit (ulimit -v) each thread beyond the first also reserves a malloc
// arena (64 MiB) and a stack (8 MiB) that count against it without being resident: 200K
// points needed 250 MB of address space on 1 thread, 320 MB on 2.
inline constexpr std::size_t kAddressSpacePerThread = std::size_t{80} << 20;

// Estimated peak bytes for n input points (saturates instead of overflowing).
std::size_t estimated_peak_bytes(std::size_t n);

struct MemoryAvailable {
  std::size_t bytes = 0;
  std::string source;          // what bounded it, for the message ("MemAvailable", ...)
  bool address_space = false;  // the bound is RLIMIT_AS (virtual memory), not RAM
};

// The least of: MemAvailable (/proc/meminfo), the cgroup's limit minus its usage (v2
// memory.max, v1 memory.limit_in_bytes), RLIMIT_AS minus this process's VmSize. The
// environment variable DT3_MEMORY_LIMIT (bytes, optional K/M/G/T suffix, powers of 1024)
// replaces all of them. nullopt when nothing is known.
std::optional<MemoryAvailable> available_memory();

// "123", "64K", "512m", "2G", "1T" -> bytes; nullopt for anything else or on overflow.
std::optional<std::size_t> parse_byte_size(std::string_view text);

// Throws kResources when n points need more vertex ids than 32 bits leave (kMaxVertices).
// Reads nothing, so it is safe to call with n beyond any real array.
void check_point_count(std::size_t n);

// Throws kResources ("... needs about X GiB, Y GiB available (source) ...") when `need`
// exceeds what is available.
void check_memory(std::size_t need, const MemoryAvailable& available, std::size_t n);

// Both checks for n points on `threads` threads, with the live limits.
void check_resources(std::size_t n, int threads);

// The library entry's guard. On the outer call it runs the checks, calls triangulate() again
// (which then returns nullopt here at once and does the work), turns std::bad_alloc and
// std::length_error into kResources, and returns the result; so pipeline.cpp needs one line.
std::optional<Triangulation> guarded_entry(const double* xyz, std::size_t n, const Options& opt);

}  // namespace dt3
