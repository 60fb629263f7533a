uno_area(core)
target_sources(uno_core PRIVATE pose_estimate.cpp se3.cpp seconds_text.cpp)
