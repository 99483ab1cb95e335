glassbench_add_test(integration_tests agreement_test.cpp footprint_test.cpp parallax_test.cpp precision_limits_test.cpp dynamic_cube_test.cpp)
target_link_libraries(integration_tests PRIVATE glassbench::raster glassbench::raytrace glassbench::scene fmt::fmt)
