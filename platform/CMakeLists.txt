# Platform adapters: the code that calls the operating system directly,
# kept out of src/ so that the library stays portable. The libcamera
# adapter comes later (issue #6).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_subdirectory(realtime)
  if(UNO_WITH_V4L2)
    add_subdirectory(v4l2)
  endif()
endif()
