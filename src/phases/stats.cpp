// stats.cpp - the statistics record of a triangulation as JSON, and peak memory.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "dt3/triangulate.hpp"

namespace dt3 {

std::size_t peak_rss_bytes() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
  return 0;
}

std::string Stats::json() const {
  std::ostringstream o;
  o.precision(6);
  o << "{\"points\": " << points << ", \"duplicates\": " << duplicates << ", \"tets\": " << tets
    << ", \"threads\": " << threads << ", \"triangulate_seconds\": " << seconds_total
    << ", \"peak_rss_bytes\": " << peak_rss_bytes
    << ", \"nondelaunay_points_after_flip\": " << nondelaunay_points_after_flip
    << ", \"nondelaunay_facets_after_flip\": " << nondelaunay_facets_after_flip
    << ", \"nondelaunay_point_share_after_flip\": "
    << (points ? double(nondelaunay_points_after_flip) / double(points) : 0.0)
    << ", \"phases\": {\"setup\": " << seconds_setup << ", \"insert\": " << seconds_insert
    << ", \"flip\": " << seconds_flip << ", \"repair\": " << seconds_repair
    << ", \"degenerate\": " << seconds_degenerate << ", \"output\": " << seconds_output << "}"
    << ", \"rounds\": " << rounds << ", \"flips23\": " << flips23 << ", \"flips32\": " << flips32
    << ", \"flips44\": " << flips44 << ", \"stars_rebuilt\": " << stars_rebuilt << ", \"degenerate_inserted\": " << degenerate_inserted
    << ", \"first_batch\": " << first_batch << ", \"cavity_slab\": " << cavity_slab << ", \"cavity_slab_again\": " << cavity_slab_again << ", \"cavity_serial\": " << cavity_serial
    << ", \"cavity_sorted\": " << cavity_sorted
    << ", \"located_by_walk\": " << located_by_walk << ", \"located_by_scan\": " << located_by_scan
    << ", \"predicates\": {\"orient_static\": " << orient_static
    << ", \"orient_semistatic\": " << orient_semistatic << ", \"orient_exact\": " << orient_exact
    << ", \"insphere_static\": " << insphere_static
    << ", \"insphere_semistatic\": " << insphere_semistatic
    << ", \"insphere_exact\": " << insphere_exact
    << ", \"insphere_perturbed\": " << insphere_perturbed << "}";
  o << ", \"per_round\": [";
  for (std::size_t i = 0; i < per_round.size(); ++i)
    o << (i ? ", " : "") << "{\"inserted\": " << per_round[i].inserted
      << ", \"flips23\": " << per_round[i].flips23 << ", \"flips32\": " << per_round[i].flips32
      << ", \"flips44\": " << per_round[i].flips44 << ", \"passes\": " << per_round[i].flip_passes << "}";
  o << "]}";
  return o.str();
}

}  // namespace dt3
