# The staged real-time pipeline (capture -> VO -> output, and the stage
# worker that runs the VO's back-end on a thread of its own). It depends on
# the facade (core) alone, so that the ThreadSanitizer stage of .ci/test
# builds it and its tests without the rest of uno.
uno_area(pipeline)
target_sources(uno_pipeline PRIVATE
  latency_histogram.cpp
  pipeline_latency.cpp
  pipeline.cpp
  inline_pipeline.cpp
  threaded_pipeline.cpp
  stage_worker.cpp)
target_link_libraries(uno_pipeline PUBLIC uno_core Threads::Threads)
