glassbench_add_test(raster_tests
  raster_test_support.cpp
  background_test.cpp
  cube_sampler_test.cpp
  sphere_optics_test.cpp
  seed_methods_test.cpp
  frame_test.cpp
  shader_sources_test.cpp
  cli_raster_test.cpp
  fresnel_approx_test.cpp
  sphere_geometry_test.cpp
  user_shader_test.cpp
  two_sided_test.cpp
)
target_link_libraries(raster_tests PRIVATE glassbench::raster glassbench::scene fmt::fmt PkgConfig::OSMESA)
# shader_sources_test builds programs through the library's private GL helpers; sphere_geometry_test
# counts vertex shader runs with a GL query.
target_include_directories(raster_tests PRIVATE ${PROJECT_SOURCE_DIR}/raster/src)
target_compile_definitions(raster_tests PRIVATE GL_GLEXT_PROTOTYPES)
