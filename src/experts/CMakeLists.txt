target_sources(uno PRIVATE pose_hypothesis.cpp)
