uno_add_test(test_io image_io_test.cpp calibration_io_test.cpp shared_data_test.cpp fixture_writers.cpp)
# The fixtures are written with the reference encoders directly.
target_link_libraries(test_io PRIVATE PNG::PNG JPEG::JPEG)
