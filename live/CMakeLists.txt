# glassbench_live: the live WebGL2 page (docs/live.md). The page's template, style and script under
# page/ are embedded as text at build time (cmake/embed_page.cmake).
set(_page_files live.html live.css live.js)
list(TRANSFORM _page_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/page/ OUTPUT_VARIABLE _page_paths)
set(_embedded ${CMAKE_CURRENT_BINARY_DIR}/page_files.cpp)
add_custom_command(
  OUTPUT ${_embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_embedded} "-DFILES=${_page_paths}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_page.cmake
  DEPENDS ${_page_paths} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_page.cmake
  COMMENT "Embedding the live page"
  VERBATIM)

add_library(glassbench_live STATIC
  src/live_page.cpp
  src/live_data.cpp
  ${_embedded}
)
add_library(glassbench::live ALIAS glassbench_live)
target_include_directories(glassbench_live PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(glassbench_live
  PUBLIC glassbench::scene
  PRIVATE glassbench::raster glassbench::raytrace glassbench::experiments OpenImageIO::OpenImageIO
          nlohmann_json::nlohmann_json fmt::fmt glassbench_warnings)
