# The subcommands as a library, so that tests can call `uno run` / `uno
# record` in-process (the golden replay test runs under qemu-user, where a
# child process of another architecture could not be started).
add_library(uno_cli_commands STATIC args.cpp expert_plot.cpp run_command.cpp run_report.cpp record_command.cpp source_factory.cpp
            camera_source.cpp cameras_command.cpp camera_height_scale.cpp mavlink_output.cpp foxglove_output.cpp run_options.cpp
            perturbation.cpp perturbed_sequence.cpp perturb_command.cpp stop_signal.cpp)
target_include_directories(uno_cli_commands PUBLIC ${UNO_INCLUDE_ROOTS}/cli)
target_link_libraries(uno_cli_commands PUBLIC uno_tools)
# --realtime (platform/realtime) where the platform has it.
if(TARGET uno_platform_realtime)
  target_link_libraries(uno_cli_commands PRIVATE uno_platform_realtime)
  target_compile_definitions(uno_cli_commands PRIVATE UNO_HAVE_REALTIME=1)
endif()

# --mavlink (platform/mavlink_link: sockets, serial ports) where built.
if(TARGET uno_platform_mavlink)
  target_link_libraries(uno_cli_commands PRIVATE uno_platform_mavlink)
  target_compile_definitions(uno_cli_commands PRIVATE UNO_HAVE_MAVLINK=1)
endif()

# --foxglove (platform/foxglove_ws: a WebSocket server) where built.
if(TARGET uno_platform_foxglove)
  target_link_libraries(uno_cli_commands PRIVATE uno_platform_foxglove)
  target_compile_definitions(uno_cli_commands PRIVATE UNO_HAVE_FOXGLOVE=1)
endif()

# Cameras (platform/v4l2) where built: its headers the CLI includes are
# free of Linux headers.
if(TARGET uno_platform_v4l2)
  target_link_libraries(uno_cli_commands PRIVATE uno_platform_v4l2)
  target_compile_definitions(uno_cli_commands PRIVATE UNO_HAVE_V4L2=1)
endif()

# libcamera cameras (platform/libcamera) where built: through the loader of
# its module, so that libcamera is mapped only when a libcamera camera is
# opened or listed (libcamera_plugin.hpp).
if(TARGET uno_platform_libcamera_loader)
  target_link_libraries(uno_cli_commands PRIVATE uno_platform_libcamera_loader)
  target_compile_definitions(uno_cli_commands PRIVATE UNO_HAVE_LIBCAMERA=1)
endif()
if(TARGET uno_platform_capture)
  target_link_libraries(uno_cli_commands PRIVATE uno_platform_capture)
endif()

add_executable(uno_cli main.cpp)
set_target_properties(uno_cli PROPERTIES OUTPUT_NAME uno)
target_compile_definitions(uno_cli PRIVATE UNO_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(uno_cli PRIVATE uno_cli_commands)
# The libcamera module takes uno's symbols from the executable: export them,
# all of platform/capture's among them (the module converts and guesses the
# camera with it, whichever adapters the executable itself uses).
if(TARGET uno_libcamera)
  add_dependencies(uno_cli uno_libcamera)
  set_target_properties(uno_cli PROPERTIES ENABLE_EXPORTS ON)
  target_sources(uno_cli PRIVATE $<TARGET_OBJECTS:uno_platform_capture>)
endif()
