# What `cmake --install` adds beyond each target's own rules (docs/library.md): the CMake package
# (find_package(glassbench CONFIG) with the glassbench::<module> targets), the pkg-config file, the
# shipped assets and the documentation, where Debian puts them.
include(CMakePackageConfigHelpers)

set(GLASSBENCH_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/glassbench)
install(EXPORT glassbench-targets NAMESPACE glassbench:: DESTINATION ${GLASSBENCH_CMAKE_INSTALL_DIR}
        COMPONENT development)
configure_package_config_file(cmake/glassbench-config.cmake.in ${PROJECT_BINARY_DIR}/glassbench-config.cmake
  INSTALL_DESTINATION ${GLASSBENCH_CMAKE_INSTALL_DIR})
# 0.x: a minor release may break the API, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/glassbench-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/glassbench-config.cmake ${PROJECT_BINARY_DIR}/glassbench-config-version.cmake
        DESTINATION ${GLASSBENCH_CMAKE_INSTALL_DIR} COMPONENT development)

# pkg-config: the prefix is found from the file's own place, so the tree can be moved.
file(RELATIVE_PATH GLASSBENCH_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
get_property(_modules GLOBAL PROPERTY GLASSBENCH_EXPORTED_LIBRARIES)
list(REVERSE _modules)  # a library before the ones it uses
list(TRANSFORM _modules PREPEND -lglassbench_ OUTPUT_VARIABLE _libs)
list(JOIN _libs " " GLASSBENCH_PC_LIBS)
configure_file(cmake/glassbench.pc.in ${PROJECT_BINARY_DIR}/glassbench.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/glassbench.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
        COMPONENT development)

# Assets: /usr/share/glassbench; the guide, the README and the licence of the environments:
# /usr/share/doc/glassbench.
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/glassbench COMPONENT runtime)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

# `make package` (docs/library.md, "Debian package"): two .debs from the install's components.
#   glassbench      (runtime):     the programs, the shared libraries, the image module, the Python
#                                  module, the assets and the docs;
#   glassbench-dev  (development): the headers, the libraries' development links, the CMake
#                                  package and the pkg-config file; Depends: glassbench (= version)
#                                  and the packages of the two libraries the public headers include.
# The runtime package's Depends come from dpkg-shlibdeps over its ELF files; our own libraries are
# found in the package's library directory (private dirs) and its shlibs file lets packages built
# against glassbench-dev depend on glassbench (>= this version) in turn.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME glassbench)
set(CPACK_PACKAGE_VENDOR glassbench)
set(CPACK_PACKAGE_CONTACT "glassbench maintainers <glassbench@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "How wrong real-time environment mapping is against an Embree ground truth")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME glassbench)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS usr/${CMAKE_INSTALL_LIBDIR})
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)  # only the runtime package holds shared objects
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY ">=")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME glassbench-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_COMPONENT_DEVELOPMENT_DEPENDS runtime)
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS "nlohmann-json3-dev, libglm-dev")
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION_SUMMARY}: the CLI, libraries, Python module, assets and docs")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION_SUMMARY}: C++ headers, CMake package and pkg-config file")
# Installing (and so packaging) never builds the whole tree first: `make package` builds it, and the
# deb_package test packages what `make test` built without rebuilding the suite under CPack.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
include(CPack)
