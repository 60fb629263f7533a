# libuno: everything the CLI and users link. Each area lists its own files in
# its own CMakeLists.txt (target_sources), so areas can grow independently.
add_library(uno STATIC)
add_library(uno::uno ALIAS uno)
target_include_directories(uno PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                      $<INSTALL_INTERFACE:include>
                               PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uno PUBLIC Eigen3::Eigen uno_build_flags
                          PRIVATE PNG::PNG JPEG::JPEG uno_opencv_core Threads::Threads)
target_compile_definitions(uno PRIVATE UNO_VERSION_STRING="${PROJECT_VERSION}")

foreach(area core camera io dataset eval frontend geometry pose loss backend experts synthetic vo pipeline)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

add_subdirectory(nn)  # uno_nn: the int8 inference engine, its own target
add_subdirectory(cli)
