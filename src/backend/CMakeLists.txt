uno_area(backend)
target_sources(uno_backend PRIVATE
  affine_depth_fit.cpp
  bundle_adjuster.cpp
  bundle_balance.cpp
  bundle_cost.cpp
  bundle_geometric.cpp
  bundle_photometric.cpp
  bundle_system.cpp
  bundle_problem.cpp
  photometric_point_selector.cpp)
# The robust loss and the reprojection Jacobian are the pose solver's.
target_link_libraries(uno_backend PUBLIC uno_core uno_pose uno_loss PRIVATE uno_camera)
