uno_area(eval)
target_sources(uno_eval PRIVATE
  trajectory_io.cpp
  trajectory_file_sink.cpp
  association.cpp
  umeyama.cpp
  ate.cpp
  rpe.cpp
  kitti_errors.cpp
  scale_drift.cpp
  plot_view.cpp
  trajectory_svg.cpp
  eval_command.cpp
  focal_consistency.cpp)
# focal_consistency tracks corners with the front-end's KLT and triangulates them.
target_link_libraries(uno_eval PUBLIC uno_core uno_frontend PRIVATE uno_camera uno_io uno_pose)
