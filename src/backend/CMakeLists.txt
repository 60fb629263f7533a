target_sources(uno PRIVATE
  affine_depth_fit.cpp
  bundle_adjuster.cpp
  bundle_cost.cpp
  bundle_system.cpp
  bundle_problem.cpp)
