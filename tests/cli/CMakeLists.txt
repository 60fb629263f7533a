uno_add_test(test_cli test_cli.cpp test_record_replay.cpp test_pipeline_cli.cpp test_camera_cli.cpp)
add_dependencies(test_cli uno_cli)
if(TARGET uno_platform_libcamera)
  target_compile_definitions(test_cli PRIVATE UNO_HAVE_LIBCAMERA=1)
endif()
# In-process `uno run`, every malloc of the process counted (own binary: the
# interposed malloc must not change what the other CLI tests measure).
uno_add_test(test_cli_allocation test_whole_process_allocation.cpp)
target_link_libraries(test_cli_allocation PRIVATE uno_cli_commands uno_malloc_counter)
