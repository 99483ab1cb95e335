# The installed tree as a user's project sees it, and the Debian packages of it (docs/library.md).
# Not in sanitizer or fuzzing trees: their libraries need the sanitizer runtime on the consumer's
# link line, which a user's project does not have.
if(GLASSBENCH_SANITIZE OR GLASSBENCH_FUZZ)
  return()
endif()
# The layout both tests check, from the variables that decide it (cmake/GlassbenchLibrary.cmake).
get_property(_libraries GLOBAL PROPERTY GLASSBENCH_EXPORTED_LIBRARIES)
list(JOIN _libraries " " GLASSBENCH_PACKAGE_TEST_LIBRARIES)
if(TARGET glassbench_python)
  set(GLASSBENCH_PACKAGE_TEST_PYTHON ${GLASSBENCH_PYTHON_EXECUTABLE})
  set(GLASSBENCH_PACKAGE_TEST_PYTHON_DIR ${GLASSBENCH_PYTHON_INSTALL_DIR})
endif()
configure_file(layout.env.in layout.env @ONLY)

add_test(NAME install_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_consumer PROPERTIES LABELS package TIMEOUT 600)

# The two .debs CPack makes of this tree (as `make package` does), unpacked and run.
add_test(NAME deb_package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(deb_package PROPERTIES LABELS package TIMEOUT 600)
