target_sources(uno PRIVATE
  p3p.cpp
  pnp.cpp
  point_set_geometry.cpp
  polynomial_roots.cpp
  pose_refine.cpp
  triangulation.cpp)
