glassbench_add_test(experiments_tests
  minimize_test.cpp
  sweep_spec_test.cpp
  charts_test.cpp
  sweep_charts_test.cpp
  budget_test.cpp
  fit_test.cpp
  stability_test.cpp
  report_test.cpp
  report_fixture.cpp
  tessellation_sweep_test.cpp
)
target_link_libraries(experiments_tests PRIVATE glassbench::experiments glassbench::raster glassbench::compare fmt::fmt)

# The report in headless Chromium (scripts/install-deps.sh installs it; the test fails without it).
glassbench_add_test(report_browser_tests report_browser_test.cpp report_fixture.cpp)
target_link_libraries(report_browser_tests PRIVATE glassbench::experiments glassbench::compare fmt::fmt)
