# What every camera adapter (v4l2, libcamera) shares: the conversions of raw
# buffers to grey, the pinhole guess without --calib, and Ctrl-C as the
# clean end of a stream. No camera API here, so both adapters link it.
add_library(uno_platform_capture STATIC grey_conversion.cpp default_camera.cpp stop_signals.cpp)
target_include_directories(uno_platform_capture PUBLIC ${PROJECT_SOURCE_DIR}/platform)
target_link_libraries(uno_platform_capture PUBLIC uno)
