uno_add_test(test_vo test_vo.cpp test_observation_ring.cpp test_depth_prior_vo.cpp test_window_bundle_prior.cpp
             test_pose_expert_vo.cpp test_pair_graph.cpp test_graph_pair_scorer.cpp test_motion_model.cpp
             test_keyframe_policy.cpp test_pose_counts.cpp test_depth_prior_fitter.cpp test_ground_plane.cpp LABELS vo)
target_link_libraries(test_vo PRIVATE uno_tools)
target_link_libraries(test_vo PRIVATE uno_allocation_counter)
