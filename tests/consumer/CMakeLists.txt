# A program that uses an installed uno the way users do: find_package(uno)
# and its imported targets. Not part of uno's build; CI (.ci/test) installs
# uno into a temporary prefix and builds this against that prefix only:
#   cmake --install build --prefix /tmp/uno-prefix
#   cmake -S tests/consumer -B /tmp/consumer -DCMAKE_PREFIX_PATH=/tmp/uno-prefix
#   cmake --build /tmp/consumer && /tmp/consumer/uno_consumer
cmake_minimum_required(VERSION 3.20)
project(uno_consumer LANGUAGES CXX)

find_package(uno 0.1 REQUIRED COMPONENTS tools)

add_executable(uno_consumer main.cpp)
# C++20, the include path, libuno.a and what it links: all from uno::uno; the
# synthetic sequence and the ATE from uno::uno_tools.
target_link_libraries(uno_consumer PRIVATE uno::uno uno::uno_tools)
