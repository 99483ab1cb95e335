# glassbench_add_fuzz_target(NAME SOURCE [LIBRARIES...]): a libFuzzer target fuzz_NAME (GLASSBENCH_FUZZ=ON,
# clang) and, in the default suite, fuzz_NAME_replay, which replays tests/fuzz/corpus/NAME/ through it;
# both link the scene library and LIBRARIES.
if(GLASSBENCH_FUZZ)
  add_custom_target(fuzz_targets)  # `make fuzz` builds only these, not the whole tree
endif()

function(glassbench_add_fuzz_target name source)
  if(GLASSBENCH_FUZZ)
    add_executable(fuzz_${name} ${source} fuzz_support.cpp)
    add_dependencies(fuzz_targets fuzz_${name})
    target_link_libraries(fuzz_${name} PRIVATE glassbench::scene ${ARGN} glassbench_warnings)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
  if(GLASSBENCH_BUILD_TESTS)
    glassbench_add_test(fuzz_${name}_replay replay_test.cpp ${source} fuzz_support.cpp)
    target_link_libraries(fuzz_${name}_replay PRIVATE glassbench::scene ${ARGN})
    target_compile_definitions(fuzz_${name}_replay PRIVATE GLASSBENCH_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
  endif()
endfunction()

glassbench_add_fuzz_target(json_reader fuzz_json_reader.cpp)
glassbench_add_fuzz_target(scene_parser fuzz_scene_parser.cpp)
glassbench_add_fuzz_target(image_reader fuzz_image_reader.cpp)
# One reader target per image format glassbench reads, each with the format fixed and its own corpus
# (corpus/image_<format>/), so libFuzzer explores one reader at a time.
foreach(format exr png hdr jpg tif)
  glassbench_add_fuzz_target(image_${format} fuzz_image_reader.cpp)
  foreach(target fuzz_image_${format} fuzz_image_${format}_replay)
    if(TARGET ${target})
      target_compile_definitions(${target} PRIVATE GLASSBENCH_FUZZ_IMAGE_EXTENSION=".${format}")
    endif()
  endforeach()
endforeach()
glassbench_add_fuzz_target(normal_map fuzz_normal_map.cpp)
glassbench_add_fuzz_target(bounds_parser fuzz_bounds_parser.cpp glassbench::compare)
glassbench_add_fuzz_target(output_path fuzz_output_path.cpp)
