# tests of src/order (paths relative to tests/)
dt3_add_test(test_order SOURCES order/test_packed_ids.cpp order/test_hilbert.cpp order/test_radix_sort.cpp)
