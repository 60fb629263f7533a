# platform/capture's host tests: the conversions to grey and the stop signals.
if(TARGET uno_platform_capture)
  uno_add_test(test_capture grey_conversion_test.cpp stop_signals_test.cpp LABELS unit capture)
  target_link_libraries(test_capture PRIVATE uno_platform_capture)
endif()
