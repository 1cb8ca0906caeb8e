# Exports one georeferenced DEM as 3D Tiles and as quantized-mesh and loads both in real CesiumJS
# (headless Chromium, SwiftShader WebGL) with cesium_check.mjs: every tile must load, the two must
# agree in height and both must show on screen. The npm packages are installed into the build
# tree once (NODE_DIR); CI needs network access to the npm registry for that first run, the check
# itself none (the browser may reach only the check's own server).
# Inputs: EXPORT (terrain-export), MAKE_DEM (terrain-make-dem), NODE, NPM, NODE_DIR, WORK_DIR,
# SCRIPT (cesium_check.mjs), CHROMIUM.
cmake_minimum_required(VERSION 3.22)

foreach(input EXPORT MAKE_DEM NODE NPM NODE_DIR WORK_DIR SCRIPT CHROMIUM)
    if(NOT ${input})
        message(FATAL_ERROR "RunCesiumCheck.cmake needs -D${input}=...")
    endif()
endforeach()

# Pinned: cesium 1.140 is the newest whose package allows Node 20 (the nodejs here; 1.141 wants
# 22; only its prebuilt Build/Cesium is used, so Debian's Node 18 merely gets an engine warning);
# puppeteer-core 24.43 is the last line that runs on Node 18 and 20 (25 wants 22.12) and drives
# Debian 12's chromium 156 over CDP. NODE_DIR is this test's own prefix: two npm runs into one
# prefix at once (ctest --parallel) would trip over each other.
include("${CMAKE_CURRENT_LIST_DIR}/InstallNodePackages.cmake")
terrain_install_node_packages("${NODE_DIR}" "${NPM}" cesium@1.140.0 puppeteer-core@24.43.1)

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run what)
    execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK_DIR}"
                    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT result EQUAL 0)
        message(FATAL_ERROR "${what} failed (${result}): ${ARGN}\n${out}${err}")
    endif()
    string(STRIP "${out}" out)
    message(STATUS "${what}: ${out}")
endfunction()

# 400 x 400 samples of 30 m (12 km a side) in UTM 32N: the island shape, -350..900 m, with sea
# for the water mask and the water tiles.
run("DEM" "${MAKE_DEM}" --size 400 --pixel 30 --relief 900 --epsg 32632 dem.tif)
run("3D Tiles" "${EXPORT}" --heightmap dem.tif --tiles 3dtiles --format 3dtiles --water)
run("quantized-mesh" "${EXPORT}" --heightmap dem.tif --tiles qm --format quantized-mesh --water)

execute_process(COMMAND "${NODE}" "${SCRIPT}" --node-dir "${NODE_DIR}" --chromium "${CHROMIUM}"
                        --terrain qm --tileset 3dtiles --out screenshots --expect-water
                        --timeout 420
                WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE result)
if(NOT result EQUAL 0)
    message(FATAL_ERROR "CesiumJS did not load the tiles cleanly (exit ${result}); screenshots in "
                        "${WORK_DIR}/screenshots")
endif()
