glassbench_add_test(stability_tests environment_stability_test.cpp renderer_stability_test.cpp)
target_link_libraries(stability_tests PRIVATE glassbench::scene glassbench::raster glassbench::raytrace fmt::fmt)
