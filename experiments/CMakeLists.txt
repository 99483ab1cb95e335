add_library(glassbench_experiments STATIC
  src/minimize.cpp
  src/sweep.cpp
  src/sweep_spec.cpp
  src/sweep_charts.cpp
  src/budget.cpp
  src/fit.cpp
  src/stability.cpp
  src/charts.cpp
  src/report.cpp
  src/report_page.cpp
  src/report_tables.cpp
)
add_library(glassbench::experiments ALIAS glassbench_experiments)
target_include_directories(glassbench_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(glassbench_experiments
  PUBLIC glassbench::scene
  PRIVATE glassbench::raster glassbench::raytrace glassbench::compare fmt::fmt glassbench_warnings)
