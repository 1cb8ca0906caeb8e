find_package(benchmark REQUIRED)
# One binary holds every benchmark, so each speed-up claim runs next to its baseline.
file(GLOB TERRAIN_BENCHMARK_SOURCES CONFIGURE_DEPENDS *.cpp)
if(TERRAIN_BENCHMARK_SOURCES)
    add_executable(terrain_benchmarks ${TERRAIN_BENCHMARK_SOURCES})
    target_include_directories(terrain_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/libterrain/src
        ${PROJECT_SOURCE_DIR}/tests
        ${PROJECT_BINARY_DIR}/libterrain/generated)
    target_link_libraries(terrain_benchmarks PRIVATE terrain terrain_warnings benchmark::benchmark
        GDAL::GDAL)
    target_compile_definitions(terrain_benchmarks PRIVATE
        TERRAIN_SEED_ASSETS_DIR="${PROJECT_SOURCE_DIR}/../shared/seed/assets")
endif()
