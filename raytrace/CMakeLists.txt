find_package(embree 3 REQUIRED)  # target: embree (no namespace); header <embree3/rtcore.h>

add_library(glassbench_raytrace STATIC
  src/sphere_mesh.cpp
  src/ray_caster.cpp
  src/transport.cpp
  src/reference.cpp
)
add_library(glassbench::raytrace ALIAS glassbench_raytrace)
target_include_directories(glassbench_raytrace PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(glassbench_raytrace
  PUBLIC glassbench::scene
  PRIVATE embree TBB::tbb glassbench_warnings)
# The transport's and the caster's loops over columns vectorise only when the compiler may evaluate
# sqrt without errno and if-convert floating-point selects; neither changes a result.
target_compile_options(glassbench_raytrace PRIVATE -fno-math-errno -fno-trapping-math)
# transport.cpp's vectorised loop is cloned per vector width (target_clones); without contraction to
# FMA every clone gives the same bits.
set_source_files_properties(src/transport.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-mprefer-vector-width=512")
