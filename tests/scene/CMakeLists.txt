glassbench_add_test(scene_tests
  camera_test.cpp
  cube_map_test.cpp
  environment_test.cpp
  equirect_map_test.cpp
  glass_test.cpp
  image_test.cpp
  normal_map_test.cpp
  scene_file_test.cpp
)
target_link_libraries(scene_tests PRIVATE glassbench::scene)
