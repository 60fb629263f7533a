uno_add_test(test_backend
  test_affine_depth.cpp
  test_backend_jacobians.cpp
  test_bundle_adjuster.cpp
  test_bundle_problem.cpp
  test_marginal_prior.cpp
  test_photometric.cpp
  test_relative_pose.cpp
  test_sliding_window.cpp LABELS unit cross)
target_link_libraries(test_backend PRIVATE uno_allocation_counter)
