# sources of src/mesh (paths relative to src/)
list(APPEND DT3_SOURCES mesh/tet_mesh.cpp mesh/tet_order.cpp)
