uno_add_test(test_vo test_vo.cpp test_odometry_config.cpp test_observation_ring.cpp test_depth_prior_vo.cpp
             test_window_bundle_prior.cpp LABELS vo)
target_link_libraries(test_vo PRIVATE uno_allocation_counter)
