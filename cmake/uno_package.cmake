# CPack: two Debian packages per architecture, from the install components
# of cmake/uno_install.cmake:
#   uno      the CLI, the example systemd unit and config (what a board needs)
#   uno-dev  libuno.a, libuno_tools.a, include/uno, find_package(uno)
# The architecture is the target's (a cross build dir packages for the
# board), not the build machine's:
#   cmake --build build --target package         -> build/uno_0.1.0_amd64.deb, uno-dev_...
#   cmake --build build-arm64 --target package   -> uno_0.1.0_arm64.deb, ...
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME uno)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "uno maintainers <uno@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME uno)
set(CPACK_DEBIAN_DEV_PACKAGE_NAME uno-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)

if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE amd64)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE arm64)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
  set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE armhf)
else()
  message(STATUS "uno: no Debian architecture for ${CMAKE_SYSTEM_PROCESSOR}; cpack will ask dpkg")
endif()

# What `readelf -d bin/uno` NEEDs, by Debian 12 package (the same names on
# amd64, arm64 and armhf), listed rather than computed by dpkg-shlibdeps,
# which cannot inspect a cross-built binary. The versions are the newest
# symbol versions the amd64 binary uses (objdump -T: GLIBC_2.35,
# GLIBCXX_3.4.29 = GCC 11); Debian 12 has glibc 2.36 and GCC 12.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS
    "libc6 (>= 2.35), libgcc-s1, libstdc++6 (>= 11), libpng16-16, libjpeg62-turbo")
# The libcamera adapter (lib/uno/uno_libcamera.so, which uno loads when a
# libcamera camera is opened or listed) links libcamera.so.0.0.3 (Debian's
# ABI-versioned package name); a camera behind it also wants the IPA modules.
if(UNO_WITH_LIBCAMERA)
  string(APPEND CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS ", libcamera0.0.3")
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "libcamera-ipa")
endif()
# Linking libuno.a needs Eigen; libuno_tools.a also libpng and libjpeg.
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libeigen3-dev, libpng-dev, libjpeg62-turbo-dev")
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "uno command-line tool (uno run/record/eval), example systemd unit and config")
set(CPACK_COMPONENT_DEV_DESCRIPTION "uno static libraries, C++ headers and CMake package (find_package(uno))")

include(CPack)
