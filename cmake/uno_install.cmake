# cmake --install: the CLI, the static libraries, the public headers, the
# CMake package (find_package(uno) -> uno::uno, uno::uno_tools) and the deployment examples
# (platform/deploy). Two components, which are also the two .deb packages
# (cmake/uno_package.cmake): runtime (what a board needs) and dev (what a
# program linking uno needs). Without --component both are installed.
include(CMakePackageConfigHelpers)

set(UNO_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/uno)

# ---- runtime: the CLI and the deployment examples ----
install(TARGETS uno_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(FILES platform/deploy/uno.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/uno COMPONENT runtime)
# Debian keeps a package's licence as /usr/share/doc/PACKAGE/copyright.
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/uno RENAME copyright COMPONENT runtime)
# The unit names the installed CLI and config by absolute path: it is
# written at install time, so that `cmake --install --prefix P` and the
# .deb (prefix /usr) each get their own paths.
install(CODE "
  set(UNO_BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  set(UNO_DATADIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/uno\")
  configure_file(\"${PROJECT_SOURCE_DIR}/platform/deploy/uno.service.in\"
                 \"${PROJECT_BINARY_DIR}/deploy/uno.service\" @ONLY)
" COMPONENT runtime)
# lib/systemd/system (not share/): where systemd looks for units shipped by
# packages (/usr/lib/systemd/system, /usr/local/lib/systemd/system), so that
# after `apt install` `systemctl enable --now uno` works; nothing enables it.
install(FILES ${PROJECT_BINARY_DIR}/deploy/uno.service DESTINATION lib/systemd/system COMPONENT runtime)

# ---- dev: static libraries, headers, CMake package ----
# uno (libuno.a, the estimator) carries the build's ABI settings
# (uno_build_flags: EIGEN_DONT_VECTORIZE, EIGEN_MAX_ALIGN_BYTES=0,
# -ffp-contract=off, C++20); uno_tools (libuno_tools.a) links uno. Two export
# sets, so that find_package(uno) imports uno::uno without the tools'
# libraries (cmake/unoConfig.cmake.in).
set_target_properties(uno_build_flags PROPERTIES EXPORT_NAME build_flags)
install(TARGETS uno uno_build_flags EXPORT unoTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS uno_tools EXPORT unoToolsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/uno DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT unoTargets NAMESPACE uno:: DESTINATION ${UNO_INSTALL_CMAKEDIR} COMPONENT dev)
install(EXPORT unoToolsTargets NAMESPACE uno:: DESTINATION ${UNO_INSTALL_CMAKEDIR} COMPONENT dev)
configure_package_config_file(cmake/unoConfig.cmake.in ${PROJECT_BINARY_DIR}/cmake/unoConfig.cmake
                              INSTALL_DESTINATION ${UNO_INSTALL_CMAKEDIR})
# 0.x: minor versions may break the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/unoConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/unoConfig.cmake ${PROJECT_BINARY_DIR}/cmake/unoConfigVersion.cmake
        DESTINATION ${UNO_INSTALL_CMAKEDIR} COMPONENT dev)
