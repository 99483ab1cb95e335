# Two programs (docs/cli.md, start-up time): glassbench runs --help, check and compare, linked
# without OSMesa/LLVM, Embree, the experiments or OIIO, and hands every other command line to
# glassbench-full, which holds every command.
add_library(glassbench_front_commands OBJECT
  command_list.cpp
  run_cli.cpp
  cmd_check.cpp
  cmd_compare.cpp
  compare_options.cpp
  output_options.cpp
  progress.cpp
)
target_link_libraries(glassbench_front_commands PUBLIC glassbench::compare CLI11::CLI11 fmt::fmt glassbench_warnings)

add_executable(glassbench-full
  glassbench_full.cpp
  app_common.cpp
  cmd_env.cpp
  cmd_raster.cpp
  cmd_reference.cpp
  cmd_sweep.cpp
  cmd_report.cpp
  cmd_budget.cpp
  cmd_fit.cpp
  cmd_stability.cpp
  cmd_live.cpp
)
target_link_libraries(glassbench-full PRIVATE glassbench_front_commands glassbench::scene CLI11::CLI11 fmt::fmt glassbench_warnings)
target_link_libraries(glassbench-full PRIVATE glassbench::raster)
target_link_libraries(glassbench-full PRIVATE glassbench::raytrace)
target_link_libraries(glassbench-full PRIVATE glassbench::compare)
target_link_libraries(glassbench-full PRIVATE glassbench::experiments)
target_link_libraries(glassbench-full PRIVATE glassbench::live)

add_executable(glassbench glassbench.cpp)
target_link_libraries(glassbench PRIVATE glassbench_front_commands glassbench::compare CLI11::CLI11 fmt::fmt glassbench_warnings)
# Shared libraries named on the link line but never called (TBB's malloc proxy, say) are not mapped.
target_link_options(glassbench PRIVATE -Wl,--as-needed)
# Building glassbench builds the program it hands commands to.
add_dependencies(glassbench glassbench-full)

# Writes assets/meshes from the generators in scene/triangle_mesh.h (docs/scene-format.md).
add_executable(make_meshes make_meshes.cpp)
target_link_libraries(make_meshes PRIVATE glassbench::scene glassbench_warnings)
