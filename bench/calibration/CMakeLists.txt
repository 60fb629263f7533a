# focal_check: a plain program (no Google Benchmark): it prints a figure
# about the data, not a timing.
add_executable(focal_check focal_check.cpp)
target_link_libraries(focal_check PRIVATE uno_tools)
