# The case list and the rendering through the real binary, shared by the suite and the regenerator.
add_library(bounds_suite_support STATIC bounds_cases.cpp)
target_link_libraries(bounds_suite_support PUBLIC glassbench_test_support glassbench::scene fmt::fmt)
target_compile_definitions(bounds_suite_support PRIVATE
  GLASSBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GLASSBENCH_BINARY="$<TARGET_FILE:glassbench>")

glassbench_add_test(bounds_suite_tests bounds_suite_test.cpp)
target_link_libraries(bounds_suite_tests PRIVATE bounds_suite_support)
target_compile_definitions(bounds_suite_tests PRIVATE GLASSBENCH_BOUNDS_CACHE="${CMAKE_CURRENT_BINARY_DIR}/reference-cache")

# Rewrites tests/bounds/expected on purpose (scripts/regenerate-bounds.sh); not part of the suite.
add_executable(bounds_regenerate regenerate_bounds.cpp)
target_link_libraries(bounds_regenerate PRIVATE bounds_suite_support glassbench_warnings)
