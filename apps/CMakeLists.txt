add_executable(glassbench
  glassbench.cpp
  app_common.cpp
  cmd_env.cpp
  cmd_raster.cpp
  cmd_report.cpp
)
target_link_libraries(glassbench PRIVATE glassbench::scene glassbench::raster glassbench::experiments CLI11::CLI11 fmt::fmt glassbench_warnings)
