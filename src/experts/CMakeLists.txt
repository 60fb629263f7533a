uno_area(experts)
target_sources(uno_experts PRIVATE pose_hypothesis.cpp)
target_link_libraries(uno_experts PUBLIC uno_core)
