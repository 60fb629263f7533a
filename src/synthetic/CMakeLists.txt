uno_area(synthetic)
target_sources(uno_synthetic PRIVATE
  scene.cpp
  texture_synthesis.cpp
  texture_atlas.cpp
  renderer.cpp
  renderer_binning.cpp
  motion.cpp
  motion_profile.cpp
  car_scene.cpp
  room_scenes.cpp
  scene_builders.cpp
  synthetic_sequence.cpp
  depth_png.cpp
  dataset_writer.cpp)
target_link_libraries(uno_synthetic PUBLIC uno_core PRIVATE uno_camera uno_io)
