find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers (data directory lookup, temporary folders).
add_library(uno_test_support INTERFACE)
target_include_directories(uno_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
# The paths CMake knows, compiled into these two files only (support/data_dir.hpp
# says why): tests look for ../shared/data next to the project unless
# UNO_DATA_DIR says otherwise.
add_library(uno_test_paths STATIC support/data_dir.cpp support/build_paths.cpp)
target_compile_definitions(uno_test_paths PRIVATE
  UNO_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  UNO_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  UNO_CLI_PATH="$<TARGET_FILE:uno_cli>")
target_link_libraries(uno_test_paths PRIVATE uno_build_flags)
target_link_libraries(uno_test_support INTERFACE uno_test_paths)

# The counting global operator new, for tests of no-allocation paths.
add_library(uno_allocation_counter OBJECT support/allocation_counter.cpp)
target_link_libraries(uno_allocation_counter PRIVATE uno_build_flags)
# The interposed malloc family, for tests that a path makes no heap call at all.
add_library(uno_malloc_counter OBJECT support/malloc_counter.cpp)
target_link_libraries(uno_malloc_counter PRIVATE uno_build_flags)

# Labels say which of .ci/test's stages run a test: unit (one part on its
# own), vo (the odometry over whole sequences), cli (the uno program and
# its commands), golden (the pinned replay hashes), cross (under qemu-user
# for aarch64 too), vm (inside the qemu VM), and the adapters' own
# (pipeline, capture, v4l2, libcamera). `ctest -L unit` runs one kind; the
# target uno_tests_<label> builds just its programs, e.g.
#   cmake --build build --target uno_tests_cross && ctest --test-dir build -L cross
# Set once the tests are discovered (the list gtest_discover_tests leaves in
# NAME_TESTS): its own PROPERTIES would read a second label as a property.
function(uno_label_test_program name)
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${labels_file} "if(DEFINED ${name}_TESTS)\n"
                            "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARGN}\")\n"
                            "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
  foreach(label IN LISTS ARGN)
    if(NOT TARGET uno_tests_${label})
      add_custom_target(uno_tests_${label})
    endif()
    add_dependencies(uno_tests_${label} ${name})
  endforeach()
endfunction()

# uno_add_test(NAME source... [LABELS label...]): links the estimator (uno);
# a test of the tools links uno_tools as well.
function(uno_add_test name)
  cmake_parse_arguments(ARG "" "" "LABELS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE uno uno_test_support GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60)
  uno_label_test_program(${name} ${ARG_LABELS})
endfunction()

foreach(area core camera io dataset eval frontend geometry pose loss backend synthetic vo pipeline train nn moe cli mavlink mcap foxglove rosbag golden deploy capture v4l2 libcamera vm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
# The estimator links alone: no libpng, libjpeg or OpenCV (tests/link).
add_subdirectory(link)
