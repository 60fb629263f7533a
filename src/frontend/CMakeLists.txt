uno_area(frontend)
target_sources(uno_frontend PRIVATE
  corner_detector.cpp
  fixed_point_patch.cpp
  gradient.cpp
  image_pyramid.cpp
  klt_tracker.cpp
  affine_patch_refiner.cpp)
target_link_libraries(uno_frontend PUBLIC uno_core)
