target_sources(uno PRIVATE odometry.cpp odometry_config.cpp track_set.cpp visual_odometry.cpp window_bundle.cpp)
