find_package(benchmark REQUIRED)

# uno_add_bench(NAME source...): a Google Benchmark program in bin/.
function(uno_add_bench name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE uno benchmark::benchmark benchmark::benchmark_main)
endfunction()

foreach(area camera frontend geometry pose backend synthetic vo pipeline)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
