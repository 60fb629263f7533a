uno_add_bench(bench_frontend bench_frontend.cpp)
# Real frames when the shared data is there ($UNO_DATA_DIR overrides).
target_compile_definitions(bench_frontend PRIVATE UNO_BENCH_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
