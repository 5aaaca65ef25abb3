# libFuzzer targets (DT3_BUILD_FUZZ=ON, clang only): one per file reader and one for the
# triangulator. scripts/fuzz.sh builds them in build-fuzz/, replays fuzz/corpus/<target>/ and
# fuzzes each target for a while.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DT3_BUILD_FUZZ needs clang's libFuzzer: configure with "
                      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
endif()

# The library gets coverage instrumentation (fuzzer-no-link) so libFuzzer can steer into it,
# and the sanitizers PUBLIC so anything linking it in this build is instrumented alike.
set(_dt3_fuzz_san -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_compile_options(dt3 PUBLIC ${_dt3_fuzz_san} PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(dt3 PUBLIC -fsanitize=address,undefined)

# CGAL is the triangulator target's second oracle (the same perturbed tets), when present.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE CACHE INTERNAL "tests only: no CGAL build-type notice")
find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_library(dt3_fuzz_cgal STATIC ${PROJECT_SOURCE_DIR}/tests/support/cgal_dt.cpp)
  target_include_directories(dt3_fuzz_cgal PUBLIC ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(dt3_fuzz_cgal PRIVATE CGAL::CGAL dt3::dt3)
endif()

function(dt3_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE dt3::dt3 dt3_warnings ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

foreach(reader xyz npy node ele neigh)
  dt3_add_fuzzer(fuzz_read_${reader})
endforeach()
if(CGAL_FOUND)
  dt3_add_fuzzer(fuzz_triangulate dt3_fuzz_cgal)
  target_compile_definitions(fuzz_triangulate PRIVATE DT3_FUZZ_HAVE_CGAL=1)
else()
  dt3_add_fuzzer(fuzz_triangulate)
endif()
