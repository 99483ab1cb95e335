# glassbench_add_library(MODULE SOURCES...): the shared library glassbench_MODULE (alias and exported
# name glassbench::MODULE, SONAME libglassbench_MODULE.so.<major>.<minor>), its public headers under
# MODULE/include/glassbench/MODULE/ installed with it (docs/library.md, "Layout").
#
# Shared in every build (docs/library.md, "Shared libraries"): the tree `make test` tests is the one
# that is installed and packaged. -fno-semantic-interposition lets GCC inline and call a library's
# own functions directly, as it does in an executable; only calls from one library into another go
# through the PLT.

# Debian's multiarch directory under every prefix (GNUInstallDirs picks it only for the prefix /usr),
# so that an install tree, the .deb (built from the same tree, prefix /usr) and the run-time paths
# below have one layout. A -DCMAKE_INSTALL_LIBDIR=... given by the user wins.
if(CMAKE_LIBRARY_ARCHITECTURE)
  set(CMAKE_INSTALL_LIBDIR lib/${CMAKE_LIBRARY_ARCHITECTURE} CACHE PATH "Object code libraries (lib/<multiarch>)")
endif()
include(GNUInstallDirs)

# The SONAME's version: 0.x releases may change the ABI with every minor version.
set(GLASSBENCH_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# Where the installed image module sits (core/CMakeLists.txt), and the run-time search paths that
# reach the libraries from an installed program and the module from libglassbench_core.so; both
# relative to the object's own place, so an installed or unpacked tree can be moved.
set(GLASSBENCH_MODULE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/glassbench)
set(GLASSBENCH_MODULE_BUILD_DIR ${PROJECT_BINARY_DIR}/lib/glassbench)
list(APPEND CMAKE_BUILD_RPATH ${GLASSBENCH_MODULE_BUILD_DIR})
set(GLASSBENCH_INSTALL_RPATH_LIB "$ORIGIN;$ORIGIN/glassbench")
file(RELATIVE_PATH _bin_to_lib /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
set(GLASSBENCH_INSTALL_RPATH_BIN "$ORIGIN/${_bin_to_lib}")

set_property(GLOBAL PROPERTY GLASSBENCH_EXPORTED_LIBRARIES "")

function(glassbench_add_library module)
  set(_target glassbench_${module})
  add_library(${_target} SHARED ${ARGN})
  add_library(glassbench::${module} ALIAS ${_target})
  set_target_properties(${_target} PROPERTIES
    EXPORT_NAME ${module}
    DEFINE_SYMBOL ""  # every symbol has default visibility: no glassbench_MODULE_EXPORTS macro to test
    VERSION ${PROJECT_VERSION}
    SOVERSION ${GLASSBENCH_SOVERSION}
    INSTALL_RPATH "${GLASSBENCH_INSTALL_RPATH_LIB}")
  target_compile_options(${_target} PRIVATE -fno-semantic-interposition)
  target_include_directories(${_target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # The warning flags are the build's own, never a consumer's.
  target_link_libraries(${_target} PRIVATE $<BUILD_INTERFACE:glassbench_warnings>)
  # The versioned file and its SONAME link in the runtime package, the development link
  # (libglassbench_MODULE.so) in the -dev package (cmake/GlassbenchPackage.cmake).
  install(TARGETS ${_target} EXPORT glassbench-targets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT development)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
  set_property(GLOBAL APPEND PROPERTY GLASSBENCH_EXPORTED_LIBRARIES ${module})
endfunction()
