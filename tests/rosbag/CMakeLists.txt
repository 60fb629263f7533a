# `uno run FILE.bag`: bags written by Debian's python3-rosbag from the
# shared sequences replay bit for bit as the folders do; damaged bags fail
# clearly.
uno_add_test(test_rosbag_cli rosbag_cli_test.cpp LABELS cli)
add_dependencies(test_rosbag_cli uno_cli)
set(uno_rosbag_launcher "")
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " uno_rosbag_launcher)
  string(APPEND uno_rosbag_launcher " ")
endif()
target_compile_definitions(test_rosbag_cli PRIVATE UNO_CLI_LAUNCHER="${uno_rosbag_launcher}"
                                                   UNO_ROSBAG_WRITER="${CMAKE_CURRENT_SOURCE_DIR}/write_rosbag.py")
