uno_add_test(test_eval
  trajectory_io_test.cpp
  trajectory_file_sink_test.cpp
  association_test.cpp
  alignment_test.cpp
  rpe_test.cpp
  kitti_errors_test.cpp
  scale_drift_test.cpp
  trajectory_svg_test.cpp
  plot_view_test.cpp
  eval_command_test.cpp
  focal_consistency_test.cpp LABELS unit)
target_link_libraries(test_eval PRIVATE uno_tools)
target_link_libraries(test_eval PRIVATE uno_allocation_counter)
