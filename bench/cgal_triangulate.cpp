// cgal_triangulate.cpp - the peer: CGAL's Delaunay_triangulation_3 on a dt3 point file, timed
// like dt3 (the triangulation alone, not file reading). Prints one JSON line (driver.hpp).
//   cgal_triangulate POINTS [--parallel] [-t THREADS]
// Sequential: range insert, which sorts the points spatially first. Parallel: the Parallel_tag
// data structure with TBB and a Spatial_lock_grid_3 over the points' bounding box, the set-up
// CGAL documents for parallel insertion; -t caps TBB's worker count.
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_3.h>

#include <memory>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include "driver.hpp"

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_3<K>;
using Cb = CGAL::Delaunay_triangulation_cell_base_3<K>;

struct Result {
  double seconds = 0;
  std::size_t cells = 0;
};

// The clock stops before the triangulation is counted or destroyed: dt3's time also ends
// when its output is built, and freeing is the caller's business in both.
template <class Dt>
Result time_insert(const std::vector<K::Point_3>& pts, typename Dt::Lock_data_structure* locks) {
  dt3::bench::Stopwatch clock;
  auto dt = std::make_unique<Dt>(pts.begin(), pts.end(), locks);
  Result r;
  r.seconds = clock.seconds();
  r.cells = dt->number_of_finite_cells();
  return r;
}

Result run_sequential(const std::vector<K::Point_3>& pts) {
  using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
  return time_insert<CGAL::Delaunay_triangulation_3<K, Tds>>(pts, nullptr);
}

#ifdef CGAL_LINKED_WITH_TBB
Result run_parallel(const std::vector<K::Point_3>& pts, int threads) {
  using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb, CGAL::Parallel_tag>;
  using Dt = CGAL::Delaunay_triangulation_3<K, Tds>;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  // 50 cells a side is CGAL's own default for the lock grid.
  typename Dt::Lock_data_structure locks(CGAL::bbox_3(pts.begin(), pts.end()), 50);
  return time_insert<Dt>(pts, &locks);
}
#endif

}  // namespace

int main(int argc, char** argv) {
  dt3::bench::DriverArgs args =
      dt3::bench::parse_driver_args(argc, argv, "cgal_triangulate POINTS [--parallel] [-t THREADS]");
  std::vector<K::Point_3> pts;
  {
    std::vector<double> xyz = dt3::read_points(args.points);
    pts.resize(xyz.size() / 3);
    for (std::size_t i = 0; i < pts.size(); ++i)
      pts[i] = K::Point_3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  }
  Result r;
  if (args.parallel) {
#ifdef CGAL_LINKED_WITH_TBB
    r = run_parallel(pts, args.threads);
#else
    std::fprintf(stderr, "cgal_triangulate: built without TBB, --parallel is unavailable\n");
    return 2;
#endif
  } else {
    args.threads = 1;
    r = run_sequential(pts);
  }
  dt3::bench::print_result(args.parallel ? "cgal-parallel" : "cgal", args.threads, pts.size(),
                           r.cells, r.seconds);
  return 0;
}
