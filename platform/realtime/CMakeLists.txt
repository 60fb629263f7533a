# --realtime for uno run: SCHED_FIFO, CPU affinity, mlockall (Linux).
add_library(uno_platform_realtime STATIC linux_realtime.cpp)
target_include_directories(uno_platform_realtime PUBLIC ${PROJECT_SOURCE_DIR}/platform)
target_link_libraries(uno_platform_realtime PUBLIC uno Threads::Threads)
