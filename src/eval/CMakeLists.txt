target_sources(uno PRIVATE
  trajectory_io.cpp
  trajectory_file_sink.cpp
  association.cpp
  umeyama.cpp
  ate.cpp
  rpe.cpp
  kitti_errors.cpp
  trajectory_svg.cpp
  eval_command.cpp
  focal_consistency.cpp)
