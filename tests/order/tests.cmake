# tests of src/order (paths relative to tests/)
dt3_add_test(test_packed_ids SOURCES order/test_packed_ids.cpp)
