uno_add_test(test_cli test_cli.cpp test_record_replay.cpp test_pipeline_cli.cpp)
add_dependencies(test_cli uno_cli)
