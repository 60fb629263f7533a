# The MAVLink encoder: ODOMETRY and HEARTBEAT frames as bytes, and uno's
# estimates as ODOMETRY values. Pure computation, no operating system:
# the links that carry the bytes (UDP, serial) are platform/mavlink_link's.
uno_area(mavlink)
target_sources(uno_mavlink PRIVATE mavlink_frame.cpp mavlink_messages.cpp odometry_stream.cpp)
target_link_libraries(uno_mavlink PUBLIC uno_core)
