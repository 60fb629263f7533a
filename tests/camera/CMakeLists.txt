uno_add_test(test_camera
  camera_create_test.cpp
  camera_round_trip_test.cpp
  camera_jacobian_test.cpp
  camera_domain_test.cpp
  camera_allocation_test.cpp LABELS unit cross)
target_link_libraries(test_camera PRIVATE uno_allocation_counter)
