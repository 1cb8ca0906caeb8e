# terrain-demo: the viewer. Argument parsing lives in its own library so tests (and fuzzers)
# exercise exactly what the program runs.
add_library(terrain_demo_options STATIC DemoOptions.cpp CameraPath.cpp)
target_include_directories(terrain_demo_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(terrain_demo_options PUBLIC terrain PRIVATE terrain_warnings)

add_executable(terrain-demo main.cpp HeadlessRun.cpp WindowRun.cpp)
target_link_libraries(terrain-demo PRIVATE terrain_demo_options terrain terrain_warnings)
install(TARGETS terrain-demo RUNTIME DESTINATION bin)
