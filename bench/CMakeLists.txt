# Micro-benchmarks (Google Benchmark). Run from the build tree, e.g.
#   build/bench/dt3_bench_predicates --benchmark_min_time=0.2
add_executable(dt3_bench_predicates bench_predicates.cpp)
target_link_libraries(dt3_bench_predicates PRIVATE dt3::dt3 benchmark::benchmark)
target_include_directories(dt3_bench_predicates PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The peers' drivers (scripts/bench.sh runs them), built from Debian packages
# (scripts/setup-bench.sh). Each reads points with dt3's reader and prints one JSON line.
# A peer whose package is missing is skipped with a message, never an error.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE CACHE INTERNAL "")
find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_executable(cgal_triangulate cgal_triangulate.cpp)
  target_link_libraries(cgal_triangulate PRIVATE dt3::dt3 CGAL::CGAL)
  # CGAL_TBB_support defines CGAL::TBB_support (CGAL_LINKED_WITH_TBB) only once TBB is found.
  # CONFIG: oneTBB 2021 ships a config file, never CGAL's old FindTBB.cmake.
  find_package(TBB CONFIG QUIET)
  # By full path: CMAKE_MODULE_PATH is empty here when CGAL was already found elsewhere
  # (tests/), so include(CGAL_TBB_support) silently found nothing.
  include(${CGAL_DIR}/CGAL_TBB_support.cmake OPTIONAL)
  if(TARGET CGAL::TBB_support)
    target_link_libraries(cgal_triangulate PRIVATE CGAL::TBB_support)
  else()
    message(STATUS "bench: TBB not found (libtbb-dev): cgal_triangulate --parallel unavailable")
  endif()
else()
  message(STATUS "bench: CGAL not found (libcgal-dev): cgal_triangulate not built")
endif()

find_path(TETGEN_INCLUDE_DIR tetgen.h)
find_library(TETGEN_LIBRARY NAMES tet)
if(TETGEN_INCLUDE_DIR AND TETGEN_LIBRARY)
  add_executable(tetgen_triangulate tetgen_triangulate.cpp)
  target_include_directories(tetgen_triangulate SYSTEM PRIVATE ${TETGEN_INCLUDE_DIR})
  target_link_libraries(tetgen_triangulate PRIVATE dt3::dt3 ${TETGEN_LIBRARY})
else()
  message(STATUS "bench: TetGen not found (libtet1.5-dev): tetgen_triangulate not built")
endif()

find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY NAMES gmsh)
if(GMSH_INCLUDE_DIR AND GMSH_LIBRARY)
  add_executable(gmsh_triangulate gmsh_triangulate.cpp)
  target_include_directories(gmsh_triangulate SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
  target_link_libraries(gmsh_triangulate PRIVATE dt3::dt3 ${GMSH_LIBRARY})
else()
  message(STATUS "bench: Gmsh not found (libgmsh-dev): gmsh_triangulate not built")
endif()
