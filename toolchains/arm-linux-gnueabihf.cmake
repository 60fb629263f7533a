# Cross-compiles uno for 32-bit Arm Linux with hardware floating point
# (older Raspberry Pi, BeagleBone) with Debian's cross toolchain, against
# the :armhf -dev packages, and runs ctest under qemu-user. Set-up on a
# Debian 12 host: .ci/setup-cross armhf (the packages of
# aarch64-linux-gnu.cmake, :armhf and crossbuild-essential-armhf). Use:
#   cmake -S . -B build-armhf -DCMAKE_TOOLCHAIN_FILE=toolchains/arm-linux-gnueabihf.cmake
set(UNO_CROSS_TRIPLE arm-linux-gnueabihf)
set(UNO_CROSS_PROCESSOR arm)
set(UNO_CROSS_QEMU qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/debian-cross.cmake)
