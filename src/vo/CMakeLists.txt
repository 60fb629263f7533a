uno_area(vo)
target_sources(uno_vo PRIVATE
  backend_scheduler.cpp
  depth_prior_fitter.cpp
  frame_pair_tracks.cpp
  initialiser.cpp
  keyframe_policy.cpp
  landmark_triangulation.cpp
  moe_frontend.cpp
  odometry.cpp
  odometry_config.cpp
  pending_frame_poser.cpp
  track_pnp.cpp
  track_set.cpp
  tracker.cpp
  visual_odometry.cpp
  window_bundle.cpp)
# pipeline: the back-end's stage worker, the stage clocks and the pipeline capacities.
target_link_libraries(uno_vo PUBLIC uno_core uno_experts uno_frontend uno_geometry uno_pose uno_backend uno_pipeline
                      uno_moe
                      PRIVATE uno_camera)
