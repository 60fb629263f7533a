uno_add_test(test_nn
  test_arena_planner.cpp
  test_fixed_point.cpp
  test_interpreter.cpp
  test_layers_exact.cpp
  test_layers_vs_float.cpp
  test_model_file.cpp
  test_simd_kernels.cpp
  LABELS unit cross)
target_link_libraries(test_nn PRIVATE uno_allocation_counter)
uno_add_test(test_nn_networks test_network_specs.cpp test_network_runners.cpp test_model_bundle.cpp LABELS unit)
target_link_libraries(test_nn_networks PRIVATE uno_allocation_counter)
