# tests of src/parallel (paths relative to tests/); append your own lines only
dt3_add_test(test_runtime SOURCES parallel/test_runtime.cpp)
dt3_add_test(test_memory SOURCES parallel/test_memory.cpp)
