// mesh_links.hpp - the output's neighbour links checked against its tets: neighbour i of t
// holds t's facet opposite vertex i (the three other vertices) and links back to t exactly
// once; -1 on the hull, whose facets are even in number (a closed triangulated surface).
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "dt3/triangulate.hpp"

namespace dt3::test {

inline void expect_links_match_tets(const Triangulation& tri, const std::string& what = "") {
  const std::size_t m = tri.size();
  std::size_t hull = 0;
  for (std::size_t t = 0; t < m; ++t)
    for (int i = 0; i < 4; ++i) {
      const std::int32_t u = tri.neighbors[4 * t + i];
      if (u < 0) {
        ++hull;
        continue;
      }
      ASSERT_LT(static_cast<std::size_t>(u), m) << what;
      int back = 0, shared = 0;
      for (int j = 0; j < 4; ++j) {
        back += tri.neighbors[4 * std::size_t(u) + j] == std::int32_t(t);
        for (int k = 0; k < 4; ++k) shared += k != i && tri.tets[4 * t + k] == tri.tets[4 * std::size_t(u) + j];
      }
      ASSERT_EQ(back, 1) << what << ": tet " << t << " neighbour " << i;
      ASSERT_EQ(shared, 3) << what << ": tet " << t << " neighbour " << i;
    }
  EXPECT_GT(hull, 0u) << what;
  EXPECT_EQ(hull % 2, 0u) << what;
}

}  // namespace dt3::test
