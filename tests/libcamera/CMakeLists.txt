# The libcamera adapter's host tests: the format choice, the completion
# queue, and a camera manager that finds no camera (the host has none: a
# clean input error, not a crash). The tests against vimc are in tests/vm.
if(TARGET uno_platform_libcamera)
  uno_add_test(test_libcamera luma_format_test.cpp completed_requests_test.cpp libcamera_open_errors_test.cpp
               libcamera_plugin_test.cpp
               LABELS unit libcamera)
  target_link_libraries(test_libcamera PRIVATE uno_platform_libcamera Threads::Threads)
endif()
