uno_add_bench(bench_backend bench_backend.cpp)
# The synthetic windows are shared with the back-end tests.
target_include_directories(bench_backend PRIVATE ${PROJECT_SOURCE_DIR}/tests/backend)
