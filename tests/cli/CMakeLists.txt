uno_add_test(test_cli test_cli.cpp test_record_replay.cpp test_pipeline_cli.cpp test_camera_cli.cpp test_perturb_cli.cpp
             test_partial_output.cpp test_input_guard.cpp
             LABELS cli)
target_link_libraries(test_cli PRIVATE uno_tools)
add_dependencies(test_cli uno_cli)
# Cross builds: the CLI tests start the target's uno through the emulator
# that runs the tests themselves (without binfmt_misc a shell cannot).
set(uno_cli_launcher "")
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " uno_cli_launcher)
  string(APPEND uno_cli_launcher " ")
endif()
target_compile_definitions(test_cli PRIVATE UNO_CLI_LAUNCHER="${uno_cli_launcher}")
if(TARGET uno_libcamera)
  target_compile_definitions(test_cli PRIVATE UNO_HAVE_LIBCAMERA=1)
endif()
# In-process `uno run`, every malloc of the process counted (own binary: the
# interposed malloc must not change what the other CLI tests measure).
uno_add_test(test_cli_allocation test_whole_process_allocation.cpp LABELS cli)
target_link_libraries(test_cli_allocation PRIVATE uno_cli_commands uno_malloc_counter)
# `uno run` and `uno record` killed with SIGKILL at seeded moments; what is left is read back.
uno_add_test(test_kill test_kill.cpp LABELS cli kill)
target_link_libraries(test_kill PRIVATE uno_tools)
add_dependencies(test_kill uno_cli)
target_compile_definitions(test_kill PRIVATE UNO_CLI_LAUNCHER="${uno_cli_launcher}")
