target_sources(uno PRIVATE pose_estimate.cpp seconds_text.cpp)
