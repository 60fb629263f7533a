# uno_nn_networks: the definitions of UNO's networks (read by the runtime and
# by the training tool) and the runtime classes that run them. Depends on the
# engine (uno_nn) and on uno's core headers (the portable PRNG, Result).
add_library(uno_nn_networks OBJECT
  build_graph.cpp
  expert_runner.cpp
  frame_encoder.cpp
  gate_runner.cpp
  graph_runner.cpp
  network_runner.cpp
  depth_prior.cpp
  encoder.cpp
  gate.cpp
  graph_scorer.cpp
  input_geometry.cpp
  model_bundle.cpp
  network_spec.cpp
  pair_correlation.cpp
  pose_expert.cpp)
add_library(uno::nn_networks ALIAS uno_nn_networks)
target_link_libraries(uno_nn_networks PUBLIC uno_nn uno_core uno_build_flags)
