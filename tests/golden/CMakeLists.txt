# Golden replays: the SHA-256 of the trajectory of a recorded replay, pinned,
# the same on x86-64, aarch64 and armhf. Calls the CLI's commands in-process
# (uno_cli_commands) so that it runs unchanged under qemu-user.
uno_add_test(test_golden test_golden_replay.cpp LABELS golden cross)
target_link_libraries(test_golden PRIVATE uno_cli_commands)
# The production networks' int8 outputs with seeded weights, pinned the same way.
uno_add_test(test_network_golden test_network_golden.cpp LABELS golden cross)
