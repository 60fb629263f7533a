uno_add_bench(bench_frontend bench_frontend.cpp)
target_link_libraries(bench_frontend PRIVATE PNG::PNG)
target_compile_definitions(bench_frontend PRIVATE UNO_BENCH_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
