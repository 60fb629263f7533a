uno_area(pose)
target_sources(uno_pose PRIVATE
  p3p.cpp
  pnp.cpp
  point_set_geometry.cpp
  polynomial_roots.cpp
  pose_refine.cpp
  triangulation.cpp)
target_link_libraries(uno_pose PUBLIC uno_core PRIVATE uno_geometry)
