# tests of src/mesh (paths relative to tests/)
dt3_add_test(test_tet_mesh SOURCES mesh/test_tet_mesh.cpp)
dt3_add_test(test_index_limits SOURCES mesh/test_index_limits.cpp)
