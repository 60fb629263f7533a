uno_area(dataset)
target_sources(uno_dataset PRIVATE
  dataset.cpp
  dataset_parts.cpp
  decimal_time.cpp
  rosbag_records.cpp
  ros_image.cpp
  ros_camera_info.cpp
  rosbag_source.cpp
  euroc_layout.cpp
  image_folder.cpp
  image_list_source.cpp
  kitti_layout.cpp
  layout_detection.cpp
  shared_layout.cpp
  times_file.cpp
  tum_intrinsics.cpp
  tum_layout.cpp)
# eval: the ground truth is read with the trajectory reader.
target_link_libraries(uno_dataset PUBLIC uno_core PRIVATE uno_camera uno_io uno_eval)
