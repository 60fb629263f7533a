# Image decoding (libpng, libjpeg-turbo) and calibration files (text formats,
# YAML through OpenCV core's FileStorage).
target_sources(uno PRIVATE
  c_file.cpp
  image_format.cpp
  png_codec.cpp
  jpeg_codec.cpp
  image_io.cpp
  text_lines.cpp
  calib_txt.cpp
  kitti_calib.cpp
  yaml_file.cpp
  yaml_fields.cpp
  distortion_model.cpp
  yaml_calibration.cpp
  euroc_extrinsics.cpp
  calibration_io.cpp)
