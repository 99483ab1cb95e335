add_executable(glassbench
  glassbench.cpp
  app_common.cpp
  cmd_env.cpp
  cmd_raster.cpp
  cmd_reference.cpp
  cmd_compare.cpp
  cmd_check.cpp
  compare_options.cpp
  cmd_sweep.cpp
  cmd_report.cpp
  cmd_budget.cpp
  cmd_fit.cpp
  cmd_stability.cpp
  cmd_live.cpp
)
target_link_libraries(glassbench PRIVATE glassbench::scene CLI11::CLI11 fmt::fmt glassbench_warnings)
target_link_libraries(glassbench PRIVATE glassbench::raster)
target_link_libraries(glassbench PRIVATE glassbench::raytrace)
target_link_libraries(glassbench PRIVATE glassbench::compare)
target_link_libraries(glassbench PRIVATE glassbench::experiments)
target_link_libraries(glassbench PRIVATE glassbench::live)
