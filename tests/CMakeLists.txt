find_package(GTest REQUIRED)
include(GoogleTest)

# glassbench_add_test(NAME SOURCES...): one GoogleTest binary per module, tests discovered by CTest.
function(glassbench_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main glassbench_warnings)
  target_compile_definitions(${name} PRIVATE
    GLASSBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GLASSBENCH_BINARY="$<TARGET_FILE:glassbench>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

add_subdirectory(scene)
add_subdirectory(cli)
