uno_add_bench(bench_pose bench_pose.cpp)
# The synthetic scenes are shared with the pose tests.
target_include_directories(bench_pose PRIVATE ${PROJECT_SOURCE_DIR}/tests/pose)
