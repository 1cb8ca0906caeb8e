find_package(GTest REQUIRED)
include(GoogleTest)

# Helpers shared by the test programs (golden-image comparison, GL test fixture).
file(GLOB TERRAIN_TEST_SUPPORT CONFIGURE_DEPENDS support/*.cpp)
add_library(terrain_test_support STATIC ${TERRAIN_TEST_SUPPORT})
target_include_directories(terrain_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/libterrain/src ${PROJECT_BINARY_DIR}/libterrain/generated)
target_link_libraries(terrain_test_support PUBLIC terrain GTest::gtest terrain_warnings GDAL::GDAL)
target_compile_definitions(terrain_test_support PUBLIC
    TERRAIN_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    TERRAIN_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
    TERRAIN_SEED_ASSETS_DIR="${PROJECT_SOURCE_DIR}/../shared/seed/assets"
    TERRAIN_PROJECT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
    TERRAIN_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
    TERRAIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(terrain_test_support terrain)

# CPU tests: no GL context needed.
file(GLOB TERRAIN_CPU_TESTS CONFIGURE_DEPENDS cpu/*.cpp)
add_executable(terrain_cpu_tests ${TERRAIN_CPU_TESTS})
target_link_libraries(terrain_cpu_tests PRIVATE terrain_test_support GTest::gtest_main)
# In two shards (GoogleTest's own sharding: every other test), so that ctest can run them side
# by side: one process would leave a core idle for most of its minutes under the sanitizers.
foreach(shard 0 1)
    add_test(NAME cpu-${shard} COMMAND terrain_cpu_tests --gtest_brief=1)
    set_tests_properties(cpu-${shard} PROPERTIES LABELS "cpu"
                         ENVIRONMENT "GTEST_TOTAL_SHARDS=2;GTEST_SHARD_INDEX=${shard}")
endforeach()

# GL tests: the same program runs once per headless back-end. TERRAIN_REQUIRE_BACKENDS=1 (set by
# CI) turns a missing back-end into a failure instead of a skip.
file(GLOB TERRAIN_GL_TESTS CONFIGURE_DEPENDS gl/*.cpp)
add_executable(terrain_gl_tests ${TERRAIN_GL_TESTS})
target_link_libraries(terrain_gl_tests PRIVATE terrain_test_support GTest::gtest_main)
# The soak test (10000 frames) has its own entries, labelled `soak`: scripts/test.sh leaves them
# out unless asked (-L soak); CI runs them.
foreach(backend egl osmesa)
    add_test(NAME gl-${backend} COMMAND terrain_gl_tests --gtest_brief=1 --gtest_filter=-*Soak*)
    set_tests_properties(gl-${backend} PROPERTIES LABELS "gl-${backend}"
        ENVIRONMENT "TERRAIN_GL_BACKEND=${backend}")
    # The glGetError path of drivers without KHR_debug, on the tests that drive whole scenes.
    add_test(NAME gl-errors-polled-${backend} COMMAND terrain_gl_tests --gtest_brief=1
             --gtest_filter=ContextGLTest.*:SceneGLTest.*)
    set_tests_properties(gl-errors-polled-${backend} PROPERTIES LABELS "gl-${backend}"
        ENVIRONMENT "TERRAIN_GL_BACKEND=${backend};TERRAIN_GL_POLL_ERRORS=1")
    add_test(NAME soak-${backend} COMMAND terrain_gl_tests --gtest_brief=1 --gtest_filter=*Soak*)
    set_tests_properties(soak-${backend} PROPERTIES LABELS "soak" TIMEOUT 1800
        ENVIRONMENT "TERRAIN_GL_BACKEND=${backend}")
endforeach()

# A window under a virtual X server (GLFW back-end), when xvfb-run is installed.
find_program(XVFB_RUN xvfb-run)
file(GLOB TERRAIN_WINDOW_TESTS CONFIGURE_DEPENDS window/*.cpp)
if(TERRAIN_HAVE_GLFW AND TERRAIN_WINDOW_TESTS)
    add_executable(terrain_window_tests ${TERRAIN_WINDOW_TESTS})
    target_link_libraries(terrain_window_tests PRIVATE terrain_test_support GTest::gtest_main)
    if(TERRAIN_BUILD_APPS)
        target_link_libraries(terrain_window_tests PRIVATE terrain_demo_options)
    endif()
    if(TARGET terrain_help_panel)
        target_link_libraries(terrain_window_tests PRIVATE terrain_help_panel)
    else()
        # Without Dear ImGui there is no panel to test.
        list(FILTER TERRAIN_WINDOW_TESTS EXCLUDE REGEX "HelpPanelTest")
        set_property(TARGET terrain_window_tests PROPERTY SOURCES ${TERRAIN_WINDOW_TESTS})
    endif()
    if(XVFB_RUN)
        # -noreset: Xvfb would otherwise reset when the last client disconnects, and a window
        # opened during the reset fails.
        add_test(NAME gl-glfw COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset"
                 $<TARGET_FILE:terrain_window_tests> --gtest_brief=1)
        set_tests_properties(gl-glfw PROPERTIES LABELS "gl-glfw")
    endif()
endif()

# The installed package works for another CMake project (and through pkg-config).
add_test(NAME install-consume
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-consume
            -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
            -DGENERATOR=${CMAKE_GENERATOR} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/RunInstallConsume.cmake)
set_tests_properties(install-consume PROPERTIES LABELS "install" TIMEOUT 600)

# glTF export: tinygltf reads the files back in the CPU tests; the Khronos glTF-Validator (npm
# package gltf-validator, installed into the build tree by the test itself) checks every variant
# terrain-export writes.
find_package(TinyGLTF REQUIRED)
target_link_libraries(terrain_cpu_tests PRIVATE TinyGLTF::TinyGLTF)
find_program(NODE_EXECUTABLE node)
find_program(NPM_EXECUTABLE npm)
if(TARGET terrain-export AND NODE_EXECUTABLE AND NPM_EXECUTABLE)
    add_test(NAME gltf-validator
        COMMAND ${CMAKE_COMMAND} -DEXPORT=$<TARGET_FILE:terrain-export>
                -DNODE=${NODE_EXECUTABLE} -DNPM=${NPM_EXECUTABLE}
                -DNODE_DIR=${CMAKE_BINARY_DIR}/node
                -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/gltf-validation
                -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/gltf/validate.mjs
                -DSEED_ASSETS=${PROJECT_SOURCE_DIR}/../shared/seed/assets
                -P ${CMAKE_CURRENT_SOURCE_DIR}/gltf/RunGltfValidation.cmake)
    set_tests_properties(gltf-validator PROPERTIES LABELS "gltf" TIMEOUT 300)
endif()

# terrain-export's and terrain-demo's argument parsers, tested through the libraries the programs
# link.
if(TARGET terrain_export_options)
    target_link_libraries(terrain_cpu_tests PRIVATE terrain_export_options)
    target_compile_definitions(terrain_cpu_tests PRIVATE TERRAIN_HAVE_EXPORT_OPTIONS=1)
endif()
if(TARGET terrain_demo_options)
    target_link_libraries(terrain_cpu_tests PRIVATE terrain_demo_options)
    target_compile_definitions(terrain_cpu_tests PRIVATE TERRAIN_HAVE_DEMO_OPTIONS=1)
endif()

# The CPU tests whose code runs threads, alone: scripts/tsan.sh builds this program under
# ThreadSanitizer, so that build compiles these nine files rather than every CPU test and the
# command-line parsers. Not built by default: terrain_cpu_tests holds the same tests.
set(TERRAIN_THREADED_TESTS GdalHeightfieldTest GltfExportTest HeightTileCacheTest
    HeightTileSourceTest HeightfieldTest TerrainLayerMapsTest TerrainMeshTest TileExportTest
    TileExportFromSourceTest)
list(TRANSFORM TERRAIN_THREADED_TESTS PREPEND cpu/)
list(TRANSFORM TERRAIN_THREADED_TESTS APPEND .cpp)
add_executable(terrain_threaded_tests EXCLUDE_FROM_ALL ${TERRAIN_THREADED_TESTS})
target_link_libraries(terrain_threaded_tests PRIVATE terrain_test_support GTest::gtest_main
    TinyGLTF::TinyGLTF)
# The GL tests whose scenes run threads beside the GL thread (the streamed terrain's tile
# workers; Scene's heightfield load), alone for the same reason (scripts/tsan.sh).
add_executable(terrain_threaded_gl_tests EXCLUDE_FROM_ALL gl/StreamingGLTest.cpp gl/SceneGLTest.cpp)
target_link_libraries(terrain_threaded_gl_tests PRIVATE terrain_test_support GTest::gtest_main)

# The command-line tests run their shells and helpers without an LD_PRELOAD the environment has
# (scripts/sanitize.sh's Mesa drivers, for LeakSanitizer); the program under test gets it back
# through TERRAIN_TEST_PRELOAD (tests/cli/tool_env.sh), terrain-export, which draws nothing, not.
set(TERRAIN_CLI_ENVIRONMENT "LD_PRELOAD=unset:")

# terrain-demo end to end, once per headless back-end.
if(TERRAIN_BUILD_APPS)
    foreach(backend egl osmesa)
        add_test(NAME cli-demo-${backend}
                 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/demo_cli.sh $<TARGET_FILE:terrain-demo> ${backend})
        set_tests_properties(cli-demo-${backend} PROPERTIES LABELS "cli;gl-${backend}" TIMEOUT 300
                             ENVIRONMENT_MODIFICATION "${TERRAIN_CLI_ENVIRONMENT}")
    endforeach()
endif()

# The bad-input catalogue (docs/bad-input.md) through both tools: exit 2, one line naming the
# input and the problem, the output folder untouched. terrain-demo renders, so once per headless
# back-end; terrain-export uses no GL.
if(TERRAIN_BUILD_APPS)
    foreach(backend egl osmesa)
        add_test(NAME cli-bad-input-demo-${backend}
                 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_demo.sh $<TARGET_FILE:terrain-demo> ${backend})
        set_tests_properties(cli-bad-input-demo-${backend} PROPERTIES LABELS "cli;gl-${backend}"
                             TIMEOUT 600 ENVIRONMENT_MODIFICATION "${TERRAIN_CLI_ENVIRONMENT}")
    endforeach()
endif()
if(TARGET terrain-export)
    add_test(NAME cli-bad-input-export
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_export.sh $<TARGET_FILE:terrain-export>)
    set_tests_properties(cli-bad-input-export PROPERTIES LABELS "cli" TIMEOUT 600
        ENVIRONMENT_MODIFICATION "${TERRAIN_CLI_ENVIRONMENT};TERRAIN_TEST_PRELOAD=unset:")
endif()

# Tiled exports read by third-party decoders: HERE's quantized-mesh decoder (heights compared with
# the DEM by check_decoded_heights) and the Khronos glTF-Validator on every 3D Tiles glb.
add_executable(check_decoded_heights tiles/check_decoded_heights.cpp)
target_link_libraries(check_decoded_heights PRIVATE terrain terrain_warnings GDAL::GDAL
    nlohmann_json::nlohmann_json)
if(TARGET terrain-export AND TARGET terrain-make-dem AND NODE_EXECUTABLE AND NPM_EXECUTABLE)
    add_test(NAME tiles-consumers
        COMMAND ${CMAKE_COMMAND} -DEXPORT=$<TARGET_FILE:terrain-export>
                -DMAKE_DEM=$<TARGET_FILE:terrain-make-dem>
                -DCHECK=$<TARGET_FILE:check_decoded_heights>
                -DNODE=${NODE_EXECUTABLE} -DNPM=${NPM_EXECUTABLE}
                -DNODE_DIR=${CMAKE_BINARY_DIR}/node-tiles
                -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/tiles-consumers
                -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                -P ${CMAKE_CURRENT_SOURCE_DIR}/tiles/RunTileConsumers.cmake)
    set_tests_properties(tiles-consumers PROPERTIES LABELS "tiles" TIMEOUT 600)
endif()

# Tiled exports in real CesiumJS: one DEM exported as quantized-mesh and as 3D Tiles, loaded by
# headless Chromium (SwiftShader WebGL) from a local server that is all the browser may reach
# (tests/tiles/cesium_check.mjs). The npm packages cesium and puppeteer-core are installed into
# the build tree by the test itself; without Debian's chromium the test is not added.
find_program(CHROMIUM_EXECUTABLE chromium)
if(TARGET terrain-export AND TARGET terrain-make-dem AND NODE_EXECUTABLE AND NPM_EXECUTABLE
   AND CHROMIUM_EXECUTABLE)
    add_test(NAME cesium-tiles
        COMMAND ${CMAKE_COMMAND} -DEXPORT=$<TARGET_FILE:terrain-export>
                -DMAKE_DEM=$<TARGET_FILE:terrain-make-dem>
                -DNODE=${NODE_EXECUTABLE} -DNPM=${NPM_EXECUTABLE}
                -DNODE_DIR=${CMAKE_BINARY_DIR}/node-cesium
                -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cesium-tiles
                -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/tiles/cesium_check.mjs
                -DCHROMIUM=${CHROMIUM_EXECUTABLE}
                -P ${CMAKE_CURRENT_SOURCE_DIR}/tiles/RunCesiumCheck.cmake)
    set_tests_properties(cesium-tiles PROPERTIES LABELS "tiles" TIMEOUT 600)
endif()
