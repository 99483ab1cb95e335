glassbench_add_test(bad_inputs_tests bad_inputs_test.cpp catalogue.cpp)
target_link_libraries(bad_inputs_tests PRIVATE glassbench::scene)
