add_executable(uno_cli main.cpp)
set_target_properties(uno_cli PROPERTIES OUTPUT_NAME uno)
target_include_directories(uno_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uno_cli PRIVATE uno)
