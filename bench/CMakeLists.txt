find_package(benchmark REQUIRED)

# The data folder's path, compiled into data_dir.cpp alone (tests/support/data_dir.hpp
# says why). Real frames when the shared data is there ($UNO_DATA_DIR overrides).
add_library(uno_bench_data_dir OBJECT ${PROJECT_SOURCE_DIR}/tests/support/data_dir.cpp)
target_compile_definitions(uno_bench_data_dir PRIVATE UNO_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
target_link_libraries(uno_bench_data_dir PRIVATE uno_build_flags)

# uno_add_bench(NAME source...): a Google Benchmark program in bin/.
function(uno_add_bench name)
  add_executable(${name} ${ARGN})
  # tests/support: the data-directory lookup the tests use too (data_dir.hpp);
  # tests/: the scenes' random draws (support/random_draws.hpp).
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support
                                             ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests)
  # uno_tools (and through it uno): the benchmarks read datasets and render scenes.
  target_link_libraries(${name} PRIVATE uno_tools uno_bench_data_dir benchmark::benchmark benchmark::benchmark_main)
endfunction()

foreach(area camera frontend geometry pose backend synthetic vo pipeline table calibration nn hard_set soak)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
