uno_add_bench(bench_nn bench_nn.cpp)
target_link_libraries(bench_nn PRIVATE uno_nn)
