uno_add_test(test_vo test_vo.cpp test_odometry_config.cpp test_observation_ring.cpp)
