uno_add_test(test_geometry
  test_essential.cpp
  test_five_point.cpp
  test_geometric_expert.cpp
  test_geometry_allocation.cpp
  test_homography.cpp
  test_levenberg_marquardt.cpp LABELS unit cross)
target_link_libraries(test_geometry PRIVATE uno_malloc_counter)
