# `uno run --mavlink`: the links (UDP socket, serial port) and the sender
# thread behind the pose sink. The frames themselves are src/mavlink's
# (bytes only); here is what calls the operating system. Its public headers
# (mavlink_sink.hpp, byte_link.hpp, link_spec.hpp) name no Linux header.
add_library(uno_platform_mavlink STATIC link_spec.cpp udp_link.cpp serial_link.cpp mavlink_sink.cpp)
target_include_directories(uno_platform_mavlink PUBLIC ${PROJECT_SOURCE_DIR}/platform)
target_link_libraries(uno_platform_mavlink PUBLIC uno_tools Threads::Threads)
