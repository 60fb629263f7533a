# libcamera capture (libcamera:INDEX or libcamera:ID) for `uno run`, `uno
# record` and `uno cameras`. Its public headers (libcamera_source.hpp,
# libcamera_camera_list.hpp, luma_format.hpp, libcamera_plugin.hpp,
# libcamera_loader.hpp) name no libcamera header; camera_manager.hpp and
# the .cpp files do. The conversions to grey, the pinhole guess and the stop
# signals are platform/capture's.
#
# The CLI does not link the adapter: it loads the module uno_libcamera
# (libcamera_plugin.hpp) through the loader when a libcamera source is
# opened or `uno cameras` runs, so that other runs never map libcamera.
# The objects once, position-independent, for the module and for the host
# tests' static library.
add_library(uno_platform_libcamera_objects OBJECT
  luma_format.cpp wake_fd.cpp camera_manager.cpp libcamera_device.cpp libcamera_camera_list.cpp libcamera_plugin.cpp)
set_target_properties(uno_platform_libcamera_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(uno_platform_libcamera_objects PUBLIC ${PROJECT_SOURCE_DIR}/platform)
# uno_tools: the sources name uno/tools/calibration_io.hpp (--calib files).
target_link_libraries(uno_platform_libcamera_objects PUBLIC uno_tools uno_platform_capture
                                                     PRIVATE PkgConfig::LIBCAMERA Threads::Threads)

# The tests' adapter, linked the ordinary way.
add_library(uno_platform_libcamera STATIC $<TARGET_OBJECTS:uno_platform_libcamera_objects>)
target_include_directories(uno_platform_libcamera PUBLIC ${PROJECT_SOURCE_DIR}/platform)
target_link_libraries(uno_platform_libcamera PUBLIC uno_tools uno_platform_capture
                                             PRIVATE PkgConfig::LIBCAMERA Threads::Threads)

# The module: libcamera linked, uno's symbols left to the executable that
# loads it (ENABLE_EXPORTS on uno_cli). Built at the path, relative to the
# executables' bin directory, where the install puts it
# (${CMAKE_INSTALL_LIBDIR}/uno beside ${CMAKE_INSTALL_BINDIR}).
file(RELATIVE_PATH uno_libcamera_plugin_reldir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/uno)
add_library(uno_libcamera MODULE $<TARGET_OBJECTS:uno_platform_libcamera_objects>)
set_target_properties(uno_libcamera PROPERTIES LINKER_LANGUAGE CXX PREFIX ""
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${uno_libcamera_plugin_reldir})
target_link_libraries(uno_libcamera PRIVATE PkgConfig::LIBCAMERA Threads::Threads)
install(TARGETS uno_libcamera LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/uno COMPONENT runtime)

# What the CLI links: dlopen and the module's path, no libcamera.
add_library(uno_platform_libcamera_loader STATIC libcamera_loader.cpp)
target_include_directories(uno_platform_libcamera_loader PUBLIC ${PROJECT_SOURCE_DIR}/platform)
target_compile_definitions(uno_platform_libcamera_loader PRIVATE
                           UNO_LIBCAMERA_PLUGIN_RELPATH="${uno_libcamera_plugin_reldir}/uno_libcamera.so")
target_link_libraries(uno_platform_libcamera_loader PUBLIC uno_tools PRIVATE ${CMAKE_DL_LIBS})
