target_sources(uno PRIVATE
  corner_detector.cpp
  fixed_point_patch.cpp
  gradient.cpp
  image_pyramid.cpp
  klt_tracker.cpp
  affine_patch_refiner.cpp)
