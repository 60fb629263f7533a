# The MAVLink output: the encoder's bytes and the estimates as ODOMETRY
# (unit), the links and the sender thread, --camera-height's scale.
if(NOT TARGET uno_platform_mavlink)
  return()
endif()
uno_add_test(test_mavlink mavlink_frame_test.cpp odometry_stream_test.cpp camera_height_scale_test.cpp link_test.cpp
             LABELS unit)
target_link_libraries(test_mavlink PRIVATE uno_platform_mavlink uno_cli_commands util)
# `uno run --mavlink` end to end, decoded by node-mavlink (tests/node).
uno_add_test(test_mavlink_cli mavlink_cli_test.cpp LABELS cli)
target_link_libraries(test_mavlink_cli PRIVATE util)
add_dependencies(test_mavlink_cli uno_cli)
set(uno_mavlink_launcher "")
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " uno_mavlink_launcher)
  string(APPEND uno_mavlink_launcher " ")
endif()
target_compile_definitions(test_mavlink_cli PRIVATE UNO_CLI_LAUNCHER="${uno_mavlink_launcher}"
                                                    UNO_NODE_CLIENTS_DIR="${PROJECT_SOURCE_DIR}/tests/node")
