uno_add_test(test_cli test_cli.cpp)
add_dependencies(test_cli uno_cli)
