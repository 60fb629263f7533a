uno_add_test(test_pose
  test_p3p.cpp
  test_pnp.cpp
  test_pose_allocation.cpp
  test_reprojection_jacobian.cpp
  test_triangulation.cpp LABELS unit cross)
target_link_libraries(test_pose PRIVATE uno_malloc_counter)
