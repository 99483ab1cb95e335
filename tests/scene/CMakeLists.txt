glassbench_add_test(scene_tests
  assets_test.cpp
  camera_test.cpp
  cube_map_test.cpp
  environment_test.cpp
  equirect_map_test.cpp
  glass_test.cpp
  image_test.cpp
  image_readers_test.cpp
  mesh_file_test.cpp
  normal_map_test.cpp
  scene_file_test.cpp
  scene_overrides_test.cpp
  triangle_mesh_test.cpp
)
target_link_libraries(scene_tests PRIVATE glassbench::scene)
