# The live view: the WebSocket and Foxglove protocol bytes and a slow
# client (unit), and `uno run --foxglove` watched by @foxglove/ws-protocol
# (tests/node).
if(NOT TARGET uno_platform_foxglove)
  return()
endif()
uno_add_test(test_foxglove websocket_test.cpp live_client_test.cpp LABELS unit)
target_link_libraries(test_foxglove PRIVATE uno_platform_foxglove)
uno_add_test(test_foxglove_cli foxglove_cli_test.cpp LABELS cli)
add_dependencies(test_foxglove_cli uno_cli)
set(uno_foxglove_launcher "")
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " uno_foxglove_launcher)
  string(APPEND uno_foxglove_launcher " ")
endif()
target_compile_definitions(test_foxglove_cli PRIVATE UNO_CLI_LAUNCHER="${uno_foxglove_launcher}"
                                                     UNO_NODE_CLIENTS_DIR="${PROJECT_SOURCE_DIR}/tests/node")
