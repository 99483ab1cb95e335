# glassbench_core: the infrastructure every module stands on (errors, JSON files, atomic outputs,
# input files, image IO, large buffers, SIMD clones, RGBE/base64). Knows nothing about scenes.
add_library(glassbench_core STATIC
  src/atomic_file.cpp
  src/exr_file.cpp
  src/image.cpp
  src/input_file.cpp
  src/json_file.cpp
  src/large_buffer.cpp
  src/memory_budget.cpp
  src/oiio_module.cpp
  src/png_check.cpp
  src/png_file.cpp
  src/rgbe.cpp
)
add_library(glassbench::core ALIAS glassbench_core)
target_include_directories(glassbench_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(glassbench_core
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE OpenEXR::OpenEXR PNG::PNG ZLIB::ZLIB ${CMAKE_DL_LIBS} fmt::fmt glassbench_warnings)

# Every OIIO call sits in this module, loaded by oiio_module.cpp on first use: linking OIIO itself
# maps about 260 shared libraries at start-up (docs/cli.md, start-up time), which a command that
# reads only EXR and PNG files never needs. The module is found where the build put it.
add_library(glassbench_oiio MODULE src/oiio_image_module.cpp)
target_include_directories(glassbench_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(glassbench_oiio PRIVATE OpenImageIO::OpenImageIO glassbench_warnings)
set_target_properties(glassbench_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden)
add_dependencies(glassbench_core glassbench_oiio)
target_compile_definitions(glassbench_core PRIVATE GLASSBENCH_OIIO_MODULE="$<TARGET_FILE:glassbench_oiio>")
