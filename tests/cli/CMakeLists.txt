glassbench_add_test(cli_tests
  env_cli_test.cpp
  run_binary.cpp
)
add_dependencies(cli_tests glassbench)
target_link_libraries(cli_tests PRIVATE glassbench::scene fmt::fmt)
