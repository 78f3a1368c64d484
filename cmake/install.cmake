# `cmake --install`: the public headers, the libraries, the command line and the CMake package
# (docs/library.md). One export set per part, so a user loads only the parts asked for and
# needs only their dependencies (cmake/footing-config.cmake.in).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(FOOTING_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/footing")

foreach(part ${FOOTING_PARTS})
  install(TARGETS footing_${part} EXPORT footing-${part}
          ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
          FILE_SET HEADERS DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  install(EXPORT footing-${part} NAMESPACE footing:: FILE footing-${part}-targets.cmake
          DESTINATION "${FOOTING_INSTALL_CMAKEDIR}")
endforeach()
install(TARGETS footing_cli RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

configure_package_config_file(cmake/footing-config.cmake.in
                              "${PROJECT_BINARY_DIR}/footing-config.cmake"
                              INSTALL_DESTINATION "${FOOTING_INSTALL_CMAKEDIR}")
# Before 1.0 a minor release may change the API (the semantic-versioning rule for 0.y.z), so
# 0.2.x satisfies a request for 0.2 and 0.3 does not.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/footing-config-version.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/footing-config.cmake"
              "${PROJECT_BINARY_DIR}/footing-config-version.cmake"
        DESTINATION "${FOOTING_INSTALL_CMAKEDIR}")
