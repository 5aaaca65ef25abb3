// driver.hpp - what every peer driver shares, so that each tool is read, timed and reported the
// same way: dt3's own point reader (the same .xyz/.npy bits for every tool), a steady clock
// around the triangulation call alone, and one JSON line on stdout.
//   DRIVER POINTS [-t THREADS] [--parallel]
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "dt3/io.hpp"
#include "dt3/triangulate.hpp"

namespace dt3::bench {

struct DriverArgs {
  std::string points;
  int threads = 1;
  bool parallel = false;
};

// Exits with status 2 and the usage line on anything it does not understand.
inline DriverArgs parse_driver_args(int argc, char** argv, const char* usage) {
  DriverArgs a;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "-t") == 0 && i + 1 < argc) {
      a.threads = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--parallel") == 0) {
      a.parallel = true;
    } else if (argv[i][0] != '-' && a.points.empty()) {
      a.points = argv[i];
    } else {
      a.points.clear();
      break;
    }
  }
  if (a.points.empty() || a.threads < 1 || a.threads > 1024) {
    std::fprintf(stderr, "usage: %s\n", usage);
    std::exit(2);
  }
  return a;
}

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

// The one line scripts/bench.sh parses; peak_rss_bytes is VmHWM, read after the run.
inline void print_result(const char* tool, int threads, std::size_t n, std::size_t tets,
                         double seconds) {
  std::printf("{\"tool\": \"%s\", \"threads\": %d, \"n\": %zu, \"tets\": %zu, "
              "\"seconds\": %.6f, \"peak_rss_bytes\": %zu}\n",
              tool, threads, n, tets, seconds, dt3::peak_rss_bytes());
  std::fflush(stdout);
}

}  // namespace dt3::bench
