include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS terrain EXPORT terrainTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY libterrain/include/terrain DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT terrainTargets NAMESPACE terrain:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/terrain)
configure_package_config_file(cmake/terrainConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/terrainConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/terrain)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/terrainConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/terrainConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/terrainConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/terrain)

# pkg-config: a static library lists what it needs in Libs (not Libs.private) so a plain
# `pkg-config --libs terrain` links.
set(TERRAIN_PC_REQUIRES "OpenImageIO gdal")
set(TERRAIN_PC_LIBS "")
if(TERRAIN_HAVE_EGL)
    string(APPEND TERRAIN_PC_REQUIRES " egl")
endif()
if(TERRAIN_HAVE_OSMESA)
    string(APPEND TERRAIN_PC_REQUIRES " osmesa")
endif()
if(TERRAIN_HAVE_GLFW)
    string(APPEND TERRAIN_PC_REQUIRES " glfw3")
endif()
file(RELATIVE_PATH TERRAIN_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file(cmake/terrain.pc.in ${CMAKE_CURRENT_BINARY_DIR}/terrain.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/terrain.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
