# uno_nn: the int8 inference engine. Self-contained: the standard library
# only, its own include root (src/, so headers are "nn/..."), uno's build
# flags. Kernels live in kernels/reference/ (every layer, int8 and float);
# an instruction-set folder beside it overrides a kernel only where it pays.
add_library(uno_nn STATIC
  arena_planner.cpp
  float_runner.cpp
  graph.cpp
  interpreter.cpp
  layer_requant.cpp
  op_dispatch.cpp
  tensor.cpp
  kernels/reference/activation_lut.cpp
  kernels/reference/concatenation.cpp
  kernels/reference/conv.cpp
  kernels/reference/correlation.cpp
  kernels/reference/depthwise_conv.cpp
  kernels/reference/fully_connected.cpp
  kernels/reference/gru.cpp
  kernels/reference/pooling.cpp)
add_library(uno::nn ALIAS uno_nn)
target_include_directories(uno_nn PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(uno_nn PUBLIC uno_build_flags)
