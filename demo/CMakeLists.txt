# terrain-demo: the viewer. Argument parsing lives in its own library so tests (and fuzzers)
# exercise exactly what the program runs.
add_library(terrain_cli_parse STATIC CliParse.cpp)
target_link_libraries(terrain_cli_parse PUBLIC terrain PRIVATE terrain_warnings)

add_library(terrain_demo_options STATIC DemoOptions.cpp CameraPath.cpp ViewerControls.cpp)
target_include_directories(terrain_demo_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(terrain_demo_options PUBLIC terrain terrain_cli_parse PRIVATE terrain_warnings)

add_executable(terrain-demo main.cpp HeadlessRun.cpp WindowRun.cpp)
target_link_libraries(terrain-demo PRIVATE terrain_demo_options terrain terrain_warnings)
install(TARGETS terrain-demo RUNTIME DESTINATION bin)

# terrain-export: the glTF exporter CLI. Its parser is a library too, for tests and fuzzers.
add_library(terrain_export_options STATIC ExportOptions.cpp)
target_include_directories(terrain_export_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(terrain_export_options PUBLIC terrain terrain_cli_parse PRIVATE terrain_warnings)

add_executable(terrain-export export_main.cpp)
target_link_libraries(terrain-export PRIVATE terrain_export_options terrain terrain_warnings)
install(TARGETS terrain-export RUNTIME DESTINATION bin)

# terrain-make-assets: regenerates assets/ (the project's own default inputs).
add_executable(terrain-make-assets make_assets_main.cpp)
target_include_directories(terrain-make-assets PRIVATE ${PROJECT_SOURCE_DIR}/libterrain/src)
target_link_libraries(terrain-make-assets PRIVATE terrain terrain_warnings)
