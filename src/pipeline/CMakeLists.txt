# The staged real-time pipeline (capture -> VO -> output, and the stage
# worker that runs the VO's back-end on a thread of its own). Its own library,
# so that the ThreadSanitizer stage of .ci/test builds it and its tests
# without the rest of uno; it depends on uno's public headers only.
add_library(uno_pipeline STATIC
  latency_histogram.cpp
  pipeline_latency.cpp
  pipeline.cpp
  inline_pipeline.cpp
  threaded_pipeline.cpp
  stage_worker.cpp)
target_include_directories(uno_pipeline PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                               $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(uno_pipeline PUBLIC Eigen3::Eigen uno_build_flags Threads::Threads)
target_link_libraries(uno PUBLIC uno_pipeline)
