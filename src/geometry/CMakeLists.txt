uno_area(geometry)
target_sources(uno_geometry PRIVATE
  cheirality.cpp
  essential.cpp
  essential_ransac.cpp
  essential_refinement.cpp
  five_point.cpp
  geometric_expert.cpp
  geometric_expert_fit.cpp
  homography.cpp
  homography_decomposition.cpp
  homography_ransac.cpp
  homography_refinement.cpp
  model_selection.cpp
  planar_pose.cpp
  rotation_fit.cpp)
target_link_libraries(uno_geometry PUBLIC uno_core uno_experts)
