uno_add_test(test_dataset
  test_decimal_time.cpp
  test_dataset_layouts.cpp
  test_dataset_errors.cpp
  test_dataset_shared_data.cpp
  test_ros_camera_info.cpp
  test_image_folder_order.cpp LABELS unit)
target_link_libraries(test_dataset PRIVATE uno_tools)
