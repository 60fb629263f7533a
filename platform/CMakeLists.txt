# Platform adapters: the code that calls the operating system directly,
# kept out of src/ so that the library stays portable. Capture adapters
# (V4L2, libcamera) come with issue #6.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_subdirectory(realtime)
endif()
