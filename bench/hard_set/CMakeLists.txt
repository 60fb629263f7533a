# The hard evaluation set's generator (run.sh drives it); not a benchmark.
add_executable(uno_hard_set make_hard_set.cpp degrade.cpp)
set_target_properties(uno_hard_set PROPERTIES OUTPUT_NAME uno-hard-set)
target_link_libraries(uno_hard_set PRIVATE uno_cli_commands uno_build_flags)
