# Installs the library, headers, CLI and data, and exports terramob::terramob
# for find_package(terramob).
include(CMakePackageConfigHelpers)

install(TARGETS terramob terramob_flags EXPORT terramobTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS terramob_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/terramob DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY terrain_db vehicles DESTINATION ${CMAKE_INSTALL_DATADIR}/terramob)

install(EXPORT terramobTargets NAMESPACE terramob:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/terramob)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/terramobConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/terramobConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/terramob)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/terramobConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/terramobConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/terramobConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/terramob)
