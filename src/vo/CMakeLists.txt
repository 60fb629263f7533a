uno_area(vo)
target_sources(uno_vo PRIVATE odometry.cpp odometry_config.cpp track_set.cpp visual_odometry.cpp window_bundle.cpp)
# pipeline: the back-end's stage worker, the stage clocks and the pipeline capacities.
target_link_libraries(uno_vo PUBLIC uno_core uno_frontend uno_geometry uno_pose uno_backend uno_pipeline
                      PRIVATE uno_camera)
