glassbench_add_test(raster_tests
  raster_test_support.cpp
  background_test.cpp
  cube_sampler_test.cpp
  fresnel_approx_test.cpp
)
target_link_libraries(raster_tests PRIVATE glassbench::raster glassbench::scene fmt::fmt)
