# The estimator links alone: a program linking uno (not uno_tools), whose
# link map and libuno.a's undefined symbols must name none of libpng,
# libjpeg, OpenCV (check_estimator_link.cmake).
add_executable(test_estimator_link estimator_only.cpp)
target_link_libraries(test_estimator_link PRIVATE uno)
set(uno_estimator_map ${CMAKE_CURRENT_BINARY_DIR}/test_estimator_link.map)
target_link_options(test_estimator_link PRIVATE "LINKER:-Map=${uno_estimator_map}")
add_test(NAME test_estimator_link.runs COMMAND test_estimator_link)
add_test(NAME test_estimator_link.no_tool_libraries
         COMMAND ${CMAKE_COMMAND} -DMAP=${uno_estimator_map} -DARCHIVE=$<TARGET_FILE:uno> -DNM=${CMAKE_NM}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_estimator_link.cmake)
set_tests_properties(test_estimator_link.runs test_estimator_link.no_tool_libraries PROPERTIES LABELS unit)
