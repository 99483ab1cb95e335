glassbench_add_test(cli_tests env_cli_test.cpp output_cli_test.cpp output_writer_test.cpp cli_habits_test.cpp sweep_shard_cli_test.cpp
                    progress_cli_test.cpp user_shader_cli_test.cpp)
target_link_libraries(cli_tests PRIVATE glassbench::scene)

# docs/experiments.md's Slurm array job on a one-node cluster the script starts and stops.
add_test(NAME slurm_array COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.sh $<TARGET_FILE:glassbench>)
set_tests_properties(slurm_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS slurm_array)
