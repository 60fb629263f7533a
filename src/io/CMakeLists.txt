# Image decoding (libpng, libjpeg-turbo), calibration and configuration
# files (text formats, YAML through uno's own reader: yaml_file.hpp) and replay
# logs (.unolog).
uno_area(io)
target_sources(uno_io PRIVATE
  c_file.cpp
  partial_output.cpp
  input_guard.cpp
  image_format.cpp
  png_codec.cpp
  jpeg_codec.cpp
  image_io.cpp
  text_lines.cpp
  calib_txt.cpp
  kitti_calib.cpp
  yaml_scalar.cpp
  yaml_flow.cpp
  yaml_parser.cpp
  yaml_file.cpp
  yaml_fields.cpp
  distortion_model.cpp
  yaml_calibration.cpp
  euroc_extrinsics.cpp
  calibration_io.cpp
  crc32.cpp
  sha256.cpp
  unolog_format.cpp
  unolog_header.cpp
  unolog_writer.cpp
  unolog_reader.cpp
  depth_folder_prior.cpp
  odometry_config_yaml.cpp
  mcap_writer.cpp
  mcap_pose_sink.cpp
  foxglove_json.cpp
  foxglove_channels.cpp
  base64.cpp
  live_frame.cpp
  live_frame_json.cpp
  live_frame_encoder.cpp)
# uno_pipeline: the slot mailbox (header only) that hands the MCAP file's frame copies to the output stage.
target_link_libraries(uno_io PUBLIC uno_core PRIVATE uno_camera uno_pipeline PNG::PNG JPEG::JPEG)
