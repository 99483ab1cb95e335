# glassbench_core: the infrastructure every module stands on (errors, JSON files, atomic outputs,
# input files, image IO, large buffers, SIMD clones, RGBE/base64). Knows nothing about scenes.
add_library(glassbench_core STATIC
  src/atomic_file.cpp
  src/image.cpp
  src/input_file.cpp
  src/json_file.cpp
  src/large_buffer.cpp
  src/memory_budget.cpp
  src/png_check.cpp
  src/rgbe.cpp
)
add_library(glassbench::core ALIAS glassbench_core)
target_include_directories(glassbench_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(glassbench_core
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE OpenImageIO::OpenImageIO fmt::fmt ZLIB::ZLIB glassbench_warnings)
