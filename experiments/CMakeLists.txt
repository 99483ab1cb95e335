# The report page's style and scripts under page/, embedded as text (cmake/embed_text_files.cmake).
set(_report_files report.css report.js table_sort.js)
list(TRANSFORM _report_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/page/ OUTPUT_VARIABLE _report_paths)
glassbench_embed_text_files(_embedded report_files FILES ${_report_paths}
  HEADER report_files.h NAMESPACE glassbench::report_detail FUNCTION report_file
  WHAT "report: no embedded page file named" COMMENT "Embedding the report page")
glassbench_add_library(experiments
  ${_embedded}
  src/minimize.cpp
  src/sweep.cpp
  src/sweep_spec.cpp
  src/sweep_charts.cpp
  src/budget.cpp
  src/fit.cpp
  src/stability.cpp
  src/failure_scenes.cpp
  src/charts.cpp
  src/report.cpp
  src/report_tables.cpp
)
target_include_directories(glassbench_experiments PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(glassbench_experiments
  PUBLIC glassbench::scene
  PRIVATE glassbench::raster glassbench::raytrace glassbench::compare fmt::fmt)
