add_library(glassbench_scene STATIC
  src/atomic_file.cpp
  src/camera.cpp
  src/cube_map.cpp
  src/environment.cpp
  src/glass.cpp
  src/image.cpp
  src/json_file.cpp
  src/normal_map.cpp
  src/scene_file.cpp
)
add_library(glassbench::scene ALIAS glassbench_scene)
target_include_directories(glassbench_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(glassbench_scene
  PUBLIC glm::glm nlohmann_json::nlohmann_json
  PRIVATE OpenImageIO::OpenImageIO fmt::fmt TBB::tbb glassbench_warnings)
