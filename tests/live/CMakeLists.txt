# The live page in headless Chromium (scripts/install-deps.sh installs it; the tests fail without it).
glassbench_add_test(live_tests live_browser_test.cpp)
target_link_libraries(live_tests PRIVATE glassbench::live glassbench::raster glassbench::raytrace glassbench::experiments fmt::fmt)

# The page's data without a browser: live_data.h is private to the live library, read from its src/.
glassbench_add_test(live_data_tests live_data_test.cpp)
target_include_directories(live_data_tests PRIVATE ${PROJECT_SOURCE_DIR}/live/src)
target_link_libraries(live_data_tests PRIVATE glassbench::live nlohmann_json::nlohmann_json)
