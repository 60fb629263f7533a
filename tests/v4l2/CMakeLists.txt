# The V4L2 adapter's host tests: formats, conversions, MJPEG, error texts
# (no device needed). The tests against a real driver are in tests/vm.
if(TARGET uno_platform_v4l2)
  uno_add_test(test_v4l2 format_negotiation_test.cpp mjpeg_decoder_test.cpp v4l2_open_errors_test.cpp LABELS unit v4l2)
  # JPEG::JPEG: the MJPEG test encodes its own frames.
  target_link_libraries(test_v4l2 PRIVATE uno_platform_v4l2 JPEG::JPEG)
endif()
