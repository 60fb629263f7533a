uno_add_bench(bench_nn bench_nn.cpp)
target_link_libraries(bench_nn PRIVATE uno)
uno_add_bench(bench_nn_networks bench_networks.cpp)
target_link_libraries(bench_nn_networks PRIVATE uno)
