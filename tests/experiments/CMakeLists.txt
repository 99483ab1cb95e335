glassbench_add_test(experiments_tests
  minimize_test.cpp
  sweep_spec_test.cpp
)
target_link_libraries(experiments_tests PRIVATE glassbench::experiments)
