uno_add_bench(bench_vo bench_vo.cpp)
