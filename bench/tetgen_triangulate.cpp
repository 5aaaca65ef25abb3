// tetgen_triangulate.cpp - the peer: TetGen 1.5's library (Debian libtet1.5-dev) on a dt3 point
// file, timed like dt3 (the tetrahedralize call alone). Prints one JSON line (driver.hpp).
//   tetgen_triangulate POINTS
// Switches: no -p/-q/-a, so TetGen computes the plain Delaunay tetrahedralization of the points
// (its convex hull filled, no Steiner points); z numbers from 0, Q keeps it quiet, N and F skip
// copying nodes and hull faces to the output, which dt3 does not produce either.
#define TETLIBRARY
#include <tetgen.h>

#include <cstring>

#include "driver.hpp"

int main(int argc, char** argv) {
  dt3::bench::DriverArgs args =
      dt3::bench::parse_driver_args(argc, argv, "tetgen_triangulate POINTS");
  args.threads = 1;  // TetGen is sequential
  tetgenio in, out;
  {
    std::vector<double> xyz = dt3::read_points(args.points);
    in.firstnumber = 0;
    in.numberofpoints = static_cast<int>(xyz.size() / 3);
    in.pointlist = new REAL[xyz.size()];  // tetgenio's destructor delete[]s it
    std::memcpy(in.pointlist, xyz.data(), xyz.size() * sizeof(double));
  }
  char switches[] = "zQNF";
  dt3::bench::Stopwatch clock;
  tetrahedralize(switches, &in, &out);
  double seconds = clock.seconds();
  // TetGen outputs only tets of the hull's interior: there are no ghost tets to drop.
  dt3::bench::print_result("tetgen", 1, static_cast<std::size_t>(in.numberofpoints),
                           static_cast<std::size_t>(out.numberoftetrahedra), seconds);
  return 0;
}
