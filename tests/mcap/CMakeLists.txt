# `uno run --out RUN.mcap` read back by @mcap/core (tests/node).
uno_add_test(test_mcap_cli mcap_cli_test.cpp LABELS cli)
add_dependencies(test_mcap_cli uno_cli)
set(uno_mcap_launcher "")
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " uno_mcap_launcher)
  string(APPEND uno_mcap_launcher " ")
endif()
target_compile_definitions(test_mcap_cli PRIVATE UNO_CLI_LAUNCHER="${uno_mcap_launcher}"
                                                 UNO_NODE_CLIENTS_DIR="${PROJECT_SOURCE_DIR}/tests/node")
