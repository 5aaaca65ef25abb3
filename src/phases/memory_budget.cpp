// memory_budget.cpp - see memory_budget.hpp.
#include "phases/memory_budget.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <new>
#include <stdexcept>

#include "dt3/error.hpp"
#include "mesh/tet_mesh.hpp"

namespace dt3 {
namespace {

constexpr std::size_t kUnknown = std::numeric_limits<std::size_t>::max();

std::size_t saturating_add(std::size_t a, std::size_t b) {
  return a > kUnknown - b ? kUnknown : a + b;
}

std::size_t saturating_mul(std::size_t a, std::size_t b) {
  return b != 0 && a > kUnknown / b ? kUnknown : a * b;
}

// The value of "Key:   123 kB" in a /proc file, in bytes; kUnknown when absent.
std::size_t proc_field_bytes(const char* file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() <= key.size() || line.compare(0, key.size(), key) != 0) continue;
    if (line[key.size()] != ':') continue;
    std::size_t kb = 0;
    const char* p = line.c_str() + key.size() + 1;
    while (*p == ' ' || *p == '\t') ++p;
    if (std::from_chars(p, line.c_str() + line.size(), kb).ec != std::errc{}) return kUnknown;
    return saturating_mul(kb, 1024);
  }
  return kUnknown;
}

// A cgroup file holding one number ("max" or an absurd v1 value mean no limit).
std::size_t read_number_file(const std::string& path) {
  std::ifstream in(path);
  std::string text;
  if (!(in >> text) || text == "max") return kUnknown;
  std::size_t v = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || ptr != text.data() + text.size()) return kUnknown;
  return v >= (std::size_t{1} << 62) ? kUnknown : v;
}

// limit - usage of the first cgroup directory that states a limit.
std::size_t cgroup_room(const std::string& limit_file, const std::string& usage_file,
                        std::initializer_list<std::string> dirs) {
  for (const std::string& dir : dirs) {
    std::size_t limit = read_number_file(dir + "/" + limit_file);
    if (limit == kUnknown) continue;
    std::size_t usage = read_number_file(dir + "/" + usage_file);
    if (usage == kUnknown) usage = 0;
    return limit > usage ? limit - usage : 0;
  }
  return kUnknown;
}

// The memory cgroup of this process, v2 ("0::/path") or v1 ("n:...memory...:/path"); a
// container often shows its own cgroup as the root, hence the root fallbacks.
std::size_t cgroup_available() {
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  std::size_t best = kUnknown;
  while (std::getline(in, line)) {
    std::size_t a = line.find(':'), b = a == std::string::npos ? a : line.find(':', a + 1);
    if (b == std::string::npos) continue;
    std::string controllers = line.substr(a + 1, b - a - 1), path = line.substr(b + 1);
    std::size_t room = kUnknown;
    if (line.compare(0, 3, "0::") == 0) {
      room = cgroup_room(
          "memory.max", "memory.current",
          {"/sys/fs/cgroup" + path, "/sys/fs/cgroup", "/sys/fs/cgroup/unified" + path});
    } else if (("," + controllers + ",").find(",memory,") != std::string::npos) {
      room = cgroup_room("memory.limit_in_bytes", "memory.usage_in_bytes",
                         {"/sys/fs/cgroup/memory" + path, "/sys/fs/cgroup/memory"});
    }
    best = std::min(best, room);
  }
  return best;
}

std::size_t address_space_available() {
  rlimit lim{};
  if (::getrlimit(RLIMIT_AS, &lim) != 0 || lim.rlim_cur == RLIM_INFINITY) return kUnknown;
  std::size_t used = proc_field_bytes("/proc/self/status", "VmSize");
  if (used == kUnknown) used = 0;
  auto cap = static_cast<std::size_t>(lim.rlim_cur);
  return cap > used ? cap - used : 0;
}

std::string gib(std::size_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g GiB", static_cast<double>(bytes) / double(1 << 30));
  return buf;
}

std::size_t planned_threads(int requested) {
  return static_cast<std::size_t>(requested > 0 ? requested : std::max(1, omp_get_max_threads()));
}

// Marks the nested triangulate() call that guarded_entry() makes.
thread_local bool t_inside_guard = false;

}  // namespace

std::size_t estimated_peak_bytes(std::size_t n) {
  return saturating_add(saturating_mul(n, kPeakBytesPerPoint), kPeakBytesFixed);
}

std::optional<std::size_t> parse_byte_size(std::string_view text) {
  std::size_t v = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || ptr == text.data()) return std::nullopt;
  std::string_view rest(ptr, static_cast<std::size_t>(text.data() + text.size() - ptr));
  if (rest.empty()) return v;
  if (rest.size() != 1) return std::nullopt;
  static constexpr std::string_view kSuffixes = "KMGT";
  const char suffix = static_cast<char>(std::toupper(static_cast<unsigned char>(rest[0])));
  std::size_t power = kSuffixes.find(suffix);
  if (power == std::string_view::npos) return std::nullopt;
  std::size_t scale = std::size_t{1} << (10 * (power + 1));
  if (v > kUnknown / scale) return std::nullopt;
  return v * scale;
}

std::optional<MemoryAvailable> available_memory() {
  if (const char* env = std::getenv("DT3_MEMORY_LIMIT")) {
    std::optional<std::size_t> v = parse_byte_size(env);
    if (!v)
      throw Error(ErrorCode::kUsage, std::string("DT3_MEMORY_LIMIT='") + env +
                                         "' is not a byte count (digits, optional K, M, G or T)");
    return MemoryAvailable{*v, "DT3_MEMORY_LIMIT", false};
  }
  MemoryAvailable best{kUnknown, "", false};
  auto consider = [&](std::size_t bytes, const char* source, bool as) {
    if (bytes < best.bytes) best = MemoryAvailable{bytes, source, as};
  };
  consider(proc_field_bytes("/proc/meminfo", "MemAvailable"), "MemAvailable", false);
  consider(cgroup_available(), "cgroup memory limit", false);
  consider(address_space_available(), "address-space limit, ulimit -v", true);
  if (best.bytes == kUnknown) return std::nullopt;
  return best;
}

void check_point_count(std::size_t n) {
  if (n > kMaxVertices)
    throw Error(ErrorCode::kResources,
                "input has " + std::to_string(n) + " points, more than the " +
                    std::to_string(kMaxVertices) + " that 32-bit vertex ids allow");
}

void check_memory(std::size_t need, const MemoryAvailable& available, std::size_t n) {
  if (need <= available.bytes) return;
  throw Error(ErrorCode::kResources, "triangulating " + std::to_string(n) + " points needs about " +
                                         gib(need) + ", " + gib(available.bytes) + " available (" +
                                         available.source + ")");
}

void check_resources(std::size_t n, int threads) {
  check_point_count(n);
  std::optional<MemoryAvailable> available = available_memory();
  if (!available) return;
  std::size_t need = estimated_peak_bytes(n);
  if (available->address_space)
    need = saturating_add(
        need, saturating_mul(planned_threads(threads) - 1, kAddressSpacePerThread));
  check_memory(need, *available, n);
}

std::optional<Triangulation> guarded_entry(const double* xyz, std::size_t n, const Options& opt) {
  if (t_inside_guard) return std::nullopt;
  // A bad thread count is a usage error, reported by triangulate() before it reads anything.
  if (opt.threads >= 0 && opt.threads <= 1024) check_resources(n, opt.threads);
  struct Inside {
    Inside() { t_inside_guard = true; }
    ~Inside() { t_inside_guard = false; }
  } inside;
  try {
    return triangulate(xyz, n, opt);
  } catch (const std::bad_alloc&) {
    throw Error(ErrorCode::kResources, "out of memory triangulating " + std::to_string(n) +
                                           " points (estimated peak " +
                                           gib(estimated_peak_bytes(n)) + ")");
  } catch (const std::length_error& e) {
    throw Error(ErrorCode::kResources, "triangulating " + std::to_string(n) +
                                           " points: a size beyond the supported range (" +
                                           e.what() + ")");
  }
}

}  // namespace dt3
