glassbench_add_test(experiments_tests
  sweep_spec_test.cpp
)
target_link_libraries(experiments_tests PRIVATE glassbench::experiments)
