// gmsh_triangulate.cpp - the peer: Gmsh's gmsh::model::mesh::tetrahedralize (Debian
// libgmsh-dev, Gmsh 4.8) on a dt3 point file, timed like dt3 (the tetrahedralize call alone).
// Prints one JSON line (driver.hpp).
//   gmsh_triangulate POINTS [-t THREADS]
// Gmsh 4.8's tetrahedralize runs its HXT Delaunay kernel only when Mesh.Algorithm3D is 10
// (HXT); otherwise it takes the older delaunay3d code, which meshes the points inside a box
// and strips the box. The thread count goes to both OpenMP settings Gmsh reads.
#include <gmsh.h>

#include "driver.hpp"

int main(int argc, char** argv) {
  dt3::bench::DriverArgs args =
      dt3::bench::parse_driver_args(argc, argv, "gmsh_triangulate POINTS [-t THREADS]");
  std::vector<double> xyz = dt3::read_points(args.points);
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.Verbosity", 1);
  gmsh::option::setNumber("General.NumThreads", args.threads);
  gmsh::option::setNumber("Mesh.MaxNumThreads3D", args.threads);
  gmsh::option::setNumber("Mesh.Algorithm3D", 10);
  gmsh::model::add("bench");
  std::vector<std::size_t> tetra;
  dt3::bench::Stopwatch clock;
  gmsh::model::mesh::tetrahedralize(xyz, tetra);
  double seconds = clock.seconds();
  dt3::bench::print_result("gmsh", args.threads, xyz.size() / 3, tetra.size() / 4, seconds);
  gmsh::finalize();
  return 0;
}
