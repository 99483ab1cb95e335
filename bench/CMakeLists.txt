find_package(benchmark REQUIRED)

add_executable(scene_bench scene_bench.cpp)
target_link_libraries(scene_bench PRIVATE glassbench::scene benchmark::benchmark glassbench_warnings)

add_executable(compare_bench compare_bench.cpp)
target_link_libraries(compare_bench PRIVATE glassbench::compare benchmark::benchmark glassbench_warnings)
