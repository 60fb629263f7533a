# The deployment examples (platform/deploy) must keep working: the example
# config through the real config parser, the unit's `uno run` command line
# through the real CLI.
uno_add_test(test_deploy test_deploy_files.cpp LABELS cli)
target_link_libraries(test_deploy PRIVATE uno_cli_commands)
target_compile_definitions(test_deploy PRIVATE UNO_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/platform/deploy")
