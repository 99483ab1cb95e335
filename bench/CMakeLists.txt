find_package(benchmark REQUIRED)

add_executable(scene_bench scene_bench.cpp)
target_link_libraries(scene_bench PRIVATE glassbench::scene benchmark::benchmark glassbench_warnings)

find_package(embree 3 REQUIRED)  # the bare-Embree baseline in raytrace_bench
add_executable(raytrace_bench raytrace_bench.cpp)
target_link_libraries(raytrace_bench PRIVATE glassbench::raytrace glassbench::scene benchmark::benchmark embree TBB::tbb glassbench_warnings)
target_compile_definitions(raytrace_bench PRIVATE GLASSBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# raytrace_bench shares the raytrace library's private Embree set-up (embree_user_geometry.h).
target_include_directories(raytrace_bench PRIVATE ${PROJECT_SOURCE_DIR}/raytrace/src)
# raster_bench reaches into the raster library's private GL helpers for its bare-GL baseline.
add_executable(raster_bench raster_bench.cpp)
target_link_libraries(raster_bench PRIVATE glassbench::raster glassbench::scene PkgConfig::OSMESA benchmark::benchmark glassbench_warnings)
target_include_directories(raster_bench PRIVATE ${PROJECT_SOURCE_DIR}/raster/src)
target_compile_definitions(raster_bench PRIVATE GL_GLEXT_PROTOTYPES GLASSBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(compare_bench compare_bench.cpp)
target_link_libraries(compare_bench PRIVATE glassbench::compare benchmark::benchmark glassbench_warnings)
