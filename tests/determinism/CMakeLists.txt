glassbench_add_test(determinism_tests environment_determinism_test.cpp)
target_link_libraries(determinism_tests PRIVATE glassbench::scene TBB::tbb)
