find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers (data directory lookup, temporary folders).
add_library(uno_test_support INTERFACE)
target_include_directories(uno_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
# Tests look for ../shared/data next to the project unless UNO_DATA_DIR says otherwise.
target_compile_definitions(uno_test_support INTERFACE
  UNO_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  UNO_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  UNO_CLI_PATH="$<TARGET_FILE:uno_cli>")

# The counting global operator new, for tests of no-allocation paths.
add_library(uno_allocation_counter OBJECT support/allocation_counter.cpp)
target_link_libraries(uno_allocation_counter PRIVATE uno_build_flags)
# The interposed malloc family, for tests that a path makes no heap call at all.
add_library(uno_malloc_counter OBJECT support/malloc_counter.cpp)
target_link_libraries(uno_malloc_counter PRIVATE uno_build_flags)

# uno_add_test(NAME source... [LABELS label...]): links the estimator (uno);
# a test of the tools links uno_tools as well.
function(uno_add_test name)
  cmake_parse_arguments(ARG "" "" "LABELS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE uno uno_test_support GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

foreach(area core camera io dataset eval frontend geometry pose loss backend synthetic vo pipeline train nn cli golden deploy capture v4l2 libcamera vm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
# The estimator links alone: no libpng, libjpeg or OpenCV (tests/link).
add_subdirectory(link)
