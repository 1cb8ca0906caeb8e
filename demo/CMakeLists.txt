# The tools' command lines are CLI11 (Debian libcli11-dev, header-only). What the tools share:
# CLI11's conventions and error messages (CliApp), option values (CliParse) and the scene
# options --config, --heightmap and --set (SceneArguments).
find_package(CLI11 CONFIG REQUIRED)
add_library(terrain_cli_parse STATIC CliApp.cpp CliParse.cpp SceneArguments.cpp)
target_include_directories(terrain_cli_parse PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(terrain_cli_parse PUBLIC terrain CLI11::CLI11 PRIVATE terrain_warnings)

# terrain-demo: the viewer. Argument parsing lives in its own library so tests (and fuzzers)
# exercise exactly what the program runs.
add_library(terrain_demo_options STATIC DemoOptions.cpp CameraPath.cpp ViewerControls.cpp)
target_include_directories(terrain_demo_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(terrain_demo_options PUBLIC terrain terrain_cli_parse PRIVATE terrain_warnings)

add_executable(terrain-demo main.cpp HeadlessRun.cpp WindowRun.cpp FrameStats.cpp)
target_link_libraries(terrain-demo PRIVATE terrain_demo_options terrain terrain_warnings)

# The help overlay / live-parameter panel (H, F1) uses Dear ImGui when it is installed.
pkg_check_modules(imgui IMPORTED_TARGET imgui)
if(imgui_FOUND AND TERRAIN_HAVE_GLFW)
    add_library(terrain_help_panel STATIC HelpPanel.cpp)
    target_include_directories(terrain_help_panel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(terrain_help_panel PUBLIC terrain terrain_demo_options PRIVATE PkgConfig::imgui glfw ${CMAKE_DL_LIBS})
    target_compile_definitions(terrain_help_panel PRIVATE GLFW_INCLUDE_NONE)
    target_link_libraries(terrain-demo PRIVATE terrain_help_panel)
    target_compile_definitions(terrain-demo PRIVATE TERRAIN_DEMO_HAVE_IMGUI=1)
    message(STATUS "terrain-demo: help panel with Dear ImGui")
else()
    message(STATUS "terrain-demo: no Dear ImGui (libimgui-dev); H prints the help to the terminal")
endif()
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
target_link_libraries(terrain-make-assets PRIVATE terrain terrain_cli_parse terrain_warnings)

# terrain-make-dem: a procedural DEM as a georeferenced GeoTIFF (real-shaped test data).
add_executable(terrain-make-dem make_dem_main.cpp ProgressBar.cpp)
target_include_directories(terrain-make-dem PRIVATE ${PROJECT_SOURCE_DIR}/libterrain/src)
target_link_libraries(terrain-make-dem PRIVATE terrain terrain_cli_parse terrain_warnings GDAL::GDAL)
