target_sources(uno PRIVATE
  backend_scheduler.cpp
  depth_prior_fitter.cpp
  initialiser.cpp
  keyframe_policy.cpp
  landmark_triangulation.cpp
  odometry.cpp
  odometry_config.cpp
  pending_frame_poser.cpp
  track_pnp.cpp
  track_set.cpp
  tracker.cpp
  visual_odometry.cpp
  window_bundle.cpp)
