# tests of src/io (included from tests/CMakeLists.txt; paths relative to tests/)
dt3_add_test(dt3_io_tests
  SOURCES io/formats_test.cpp io/xyz_test.cpp io/npy_test.cpp io/tetgen_test.cpp
          io/atomic_write_test.cpp)
dt3_add_test(dt3_io_slow_tests SOURCES io/io_slow_test.cpp LABELS slow)
dt3_add_test(dt3_io_bad_files_tests SOURCES io/bad_files_test.cpp)
