# Every dependency is a Debian package; see README.md for the list the scripts install.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(meshoptimizer REQUIRED)
# OpenImageIO's own CMake config fails on a plain Debian install; pkg-config works.
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
# GDAL reads georeferenced rasters (GeoTIFF, COG, .hgt, VRT, ...): its own CMake config where it
# has one (Debian 12 does), else CMake's FindGDAL; both give GDAL::GDAL.
find_package(GDAL CONFIG QUIET)
if(NOT GDAL_FOUND)
    find_package(GDAL REQUIRED)
endif()

# GL back-ends: each one is built when its development files are present.
find_package(OpenGL COMPONENTS EGL)
pkg_check_modules(OSMesa IMPORTED_TARGET osmesa)
find_package(glfw3 3.3 QUIET)

set(TERRAIN_HAVE_EGL OFF)
if(OpenGL_EGL_FOUND)
    set(TERRAIN_HAVE_EGL ON)
endif()
set(TERRAIN_HAVE_OSMESA ${OSMesa_FOUND})
set(TERRAIN_HAVE_GLFW ${glfw3_FOUND})
if(NOT TERRAIN_HAVE_OSMESA)
    set(TERRAIN_HAVE_OSMESA OFF)
endif()
if(NOT TERRAIN_HAVE_GLFW)
    set(TERRAIN_HAVE_GLFW OFF)
endif()
message(STATUS "libterrain GL back-ends: EGL=${TERRAIN_HAVE_EGL} OSMesa=${TERRAIN_HAVE_OSMESA} GLFW=${TERRAIN_HAVE_GLFW}")
if(NOT TERRAIN_HAVE_EGL AND NOT TERRAIN_HAVE_OSMESA AND NOT TERRAIN_HAVE_GLFW)
    message(FATAL_ERROR "libterrain needs at least one GL back-end: install libegl-dev, libosmesa6-dev or libglfw3-dev")
endif()
