# The `glassbench` Python module (docs/python.md): compare, check, scenes and both renderers on NumPy
# arrays, built with Debian's pybind11 for Debian's /usr/bin/python3. It links the shared libraries,
# found through its run-time path (installed: from lib/python3/dist-packages to lib/<multiarch>),
# and they find the image module through theirs. Not built in sanitizer or fuzzing trees: an instrumented
# extension cannot load into the uninstrumented interpreter.
if(GLASSBENCH_SANITIZE OR GLASSBENCH_FUZZ)
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
# Debian's interpreter, whose site-packages hold python3-numpy and python3-pybind11 (not whichever
# python3 comes first on PATH).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(GLASSBENCH_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "The interpreter the module is built for (tests/python)")
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(glassbench_python glassbench_python.cpp)
set_target_properties(glassbench_python PROPERTIES OUTPUT_NAME glassbench
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(glassbench_python PRIVATE glassbench::compare glassbench::raytrace glassbench::raster
                      glassbench::scene nlohmann_json::nlohmann_json glassbench_warnings)
set(GLASSBENCH_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Where the Python module is installed, under the prefix")
file(RELATIVE_PATH _py_to_lib /${GLASSBENCH_PYTHON_INSTALL_DIR} /${CMAKE_INSTALL_LIBDIR})
set_target_properties(glassbench_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_py_to_lib}")
install(TARGETS glassbench_python LIBRARY DESTINATION ${GLASSBENCH_PYTHON_INSTALL_DIR} COMPONENT runtime)
