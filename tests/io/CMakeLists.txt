uno_add_test(test_io image_io_test.cpp calibration_io_test.cpp shared_data_test.cpp fixture_writers.cpp
             crc32_test.cpp sha256_test.cpp unolog_bytes_test.cpp unolog_round_trip_test.cpp unolog_damage_test.cpp
             unolog_allocation_test.cpp depth_folder_prior_test.cpp text_lines_test.cpp odometry_config_io_test.cpp
             fuzz_findings_test.cpp yaml_file_test.cpp live_frame_test.cpp sixteen_bit_test.cpp
             LABELS unit)
target_link_libraries(test_io PRIVATE uno_tools)
# The fixtures are written with the reference encoders directly.
target_link_libraries(test_io PRIVATE PNG::PNG JPEG::JPEG)
# The replay log's no-allocation tests count operator new calls.
target_link_libraries(test_io PRIVATE uno_allocation_counter)
