glassbench_add_test(compare_tests
  bounds_test.cpp
  check_cli_test.cpp
  compare_cli_test.cpp
  flip_reference_test.cpp
  flip_test.cpp
  heatmap_test.cpp
  metrics_test.cpp
  object_regions_test.cpp
  regions_test.cpp
  ssim_test.cpp
  statistics_test.cpp
  test_images.cpp
)
target_link_libraries(compare_tests PRIVATE glassbench::compare fmt::fmt)
