glassbench_add_test(determinism_tests environment_determinism_test.cpp renderer_determinism_test.cpp)
target_link_libraries(determinism_tests PRIVATE glassbench::scene glassbench::raster glassbench::raytrace TBB::tbb)
target_include_directories(determinism_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/raytrace)  # test_scenes.h
