# cmake --install: bin/v3c, public headers, libraries, the image module (lib/v3c/v3c_image.so)
# and a package config for find_package(v3c).
include(CMakePackageConfigHelpers)

install(TARGETS v3c_warnings v3c_options v3c_syntax v3c_parser v3c_analyzer v3c_decoder EXPORT v3cTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS v3c_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS v3c_image LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/v3c)
install(DIRECTORY syntax/include/ parser/include/ analyzer/include/ decoder/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT v3cTargets NAMESPACE v3c:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/v3c)

configure_package_config_file(cmake/v3cConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/v3cConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/v3c)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/v3cConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/v3cConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/v3cConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/v3c)
