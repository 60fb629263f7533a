uno_add_test(test_synthetic
  test_det_math.cpp
  test_renderer.cpp
  test_motion_profiles.cpp
  test_sequence.cpp
  test_scene_coverage.cpp
  test_dataset_writer.cpp
  test_no_allocation.cpp LABELS unit)
target_link_libraries(test_synthetic PRIVATE uno_tools)
target_link_libraries(test_synthetic PRIVATE uno_allocation_counter)
