# uno_nn: the int8 inference engine. Self-contained: the standard library
# only (headers "nn/...", through the area's include root), uno's build
# flags. Kernels live in kernels/reference/ (every layer, int8 and float);
# an instruction-set folder beside it overrides a kernel only where it pays.
uno_include_root(nn nn ${CMAKE_CURRENT_SOURCE_DIR})
add_library(uno_nn OBJECT
  arena_planner.cpp
  crc32.cpp
  float_runner.cpp
  graph.cpp
  graph_macs.cpp
  interpreter.cpp
  layer_requant.cpp
  model_format.cpp
  model_loader.cpp
  model_writer.cpp
  op_dispatch.cpp
  tensor.cpp
  kernels/kernels.cpp
  kernels/reference/activation_lut.cpp
  kernels/reference/concatenation.cpp
  kernels/reference/conv.cpp
  kernels/reference/correlation.cpp
  kernels/reference/depthwise_conv.cpp
  kernels/reference/fully_connected.cpp
  kernels/reference/gru.cpp
  kernels/reference/pooling.cpp
  kernels/reference/resample.cpp)
add_library(uno::nn ALIAS uno_nn)
target_include_directories(uno_nn PUBLIC $<BUILD_INTERFACE:${UNO_INCLUDE_ROOTS}/nn>)
target_link_libraries(uno_nn PUBLIC uno_build_flags)

# AVX2 twins of the kernels that pay (bench/nn): only these files are built
# with -mavx2; kernels.cpp picks them at run time if the CPU has AVX2.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(uno_nn_avx2_sources kernels/avx2/conv.cpp kernels/avx2/correlation.cpp)
  target_sources(uno_nn PRIVATE ${uno_nn_avx2_sources})
  set_source_files_properties(${uno_nn_avx2_sources} PROPERTIES COMPILE_OPTIONS -mavx2)
  target_compile_definitions(uno_nn PUBLIC UNO_NN_HAVE_AVX2=1)
endif()
add_subdirectory(networks)  # uno_nn_networks: the network definitions and their runners
