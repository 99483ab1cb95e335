# The live page in headless Chromium (scripts/install-deps.sh installs it; the tests fail without it).
glassbench_add_test(live_tests live_browser_test.cpp)
target_link_libraries(live_tests PRIVATE glassbench::live glassbench::raster glassbench::raytrace glassbench::experiments fmt::fmt)
