glassbench_add_test(raytrace_tests
  fresnel_test.cpp
  closed_form_test.cpp
  energy_test.cpp
  robustness_test.cpp
  sampling_test.cpp
  mesh_test.cpp
  cli_test.cpp
  bypass_test.cpp
  independent_truth_test.cpp
  nearby_environment_test.cpp
  interface_test.cpp
  recursive_oracle_test.cpp
  objects_test.cpp
  spectral_test.cpp
)
target_link_libraries(raytrace_tests PRIVATE glassbench::raytrace glassbench::scene TBB::tbb fmt::fmt)
# bypass_test.cpp reaches RayCaster's forced Embree path through an internal header.
target_include_directories(raytrace_tests PRIVATE ${PROJECT_SOURCE_DIR}/raytrace/src)
# interface_test.cpp and recursive_oracle_test.cpp compare the transport's bits with scalar code
# compiled here, which must not contract to FMA either (whatever -march the build is given).
target_compile_options(raytrace_tests PRIVATE -ffp-contract=off)
