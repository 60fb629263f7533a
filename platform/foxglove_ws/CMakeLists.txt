# `uno run --foxglove [HOST:]PORT`: the live view, a Foxglove WebSocket
# protocol server of our own (the handshake, frames and the few messages
# uno needs; see README.md for why not libwebsockets) on a sender thread
# of its own. Its public headers name no Linux header.
add_library(uno_platform_foxglove STATIC websocket_accept.cpp websocket_frame.cpp http_upgrade.cpp
            foxglove_protocol.cpp listen_spec.cpp live_client.cpp foxglove_server.cpp)
target_include_directories(uno_platform_foxglove PUBLIC ${PROJECT_SOURCE_DIR}/platform)
target_link_libraries(uno_platform_foxglove PUBLIC uno_tools Threads::Threads)
