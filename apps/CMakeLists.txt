add_executable(glassbench
  glassbench.cpp
  app_common.cpp
  cmd_env.cpp
  cmd_raster.cpp
  cmd_compare.cpp
  cmd_check.cpp
  compare_options.cpp
)
target_link_libraries(glassbench PRIVATE glassbench::scene CLI11::CLI11 fmt::fmt glassbench_warnings)
target_link_libraries(glassbench PRIVATE glassbench::raster)
target_link_libraries(glassbench PRIVATE glassbench::compare)
  cmd_reference.cpp
)
target_link_libraries(glassbench PRIVATE glassbench::scene glassbench::raytrace CLI11::CLI11 fmt::fmt glassbench_warnings)
  cmd_report.cpp
)
target_link_libraries(glassbench PRIVATE glassbench::scene glassbench::raster glassbench::experiments CLI11::CLI11 fmt::fmt glassbench_warnings)
