target_sources(uno PRIVATE
  dataset.cpp
  dataset_parts.cpp
  decimal_time.cpp
  euroc_layout.cpp
  image_folder.cpp
  image_list_source.cpp
  kitti_layout.cpp
  layout_detection.cpp
  shared_layout.cpp
  times_file.cpp
  tum_intrinsics.cpp
  tum_layout.cpp)
