# Platform adapters: the code that calls the operating system directly,
# kept out of src/ so that the library stays portable.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_subdirectory(realtime)
  if(UNO_WITH_V4L2 OR UNO_WITH_LIBCAMERA)
    add_subdirectory(capture)
  endif()
  if(UNO_WITH_V4L2)
    add_subdirectory(v4l2)
  endif()
  if(UNO_WITH_LIBCAMERA)
    add_subdirectory(libcamera)
  endif()
endif()
