target_sources(uno PRIVATE
  bundle_adjuster.cpp
  bundle_problem.cpp)
