cmake_minimum_required(VERSION 3.22)
project(terrain VERSION 0.1.0 DESCRIPTION "Terrain rendering library on OpenGL 3.3 core" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TERRAIN_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(TERRAIN_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(TERRAIN_BUILD_BENCHMARKS "Build the Google Benchmark suite" ${PROJECT_IS_TOP_LEVEL})
option(TERRAIN_BUILD_APPS "Build terrain-demo and terrain-export" ${PROJECT_IS_TOP_LEVEL})
option(TERRAIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TERRAIN_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; docs/fuzzing.md)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TerrainWarnings)
include(TerrainDependencies)

include(TerrainSanitizers)

# Before the libraries: fuzzing instruments every target of the build.
if(TERRAIN_FUZZ)
    include(TerrainFuzz)
endif()
add_subdirectory(libterrain)
if(TERRAIN_BUILD_APPS)
    add_subdirectory(demo)
endif()
if(TERRAIN_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
    add_subdirectory(docs/examples)
endif()
if(TERRAIN_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()

include(TerrainInstall)
