# Third-party consumers of the tiled exports, offline once the npm packages are installed: every
# quantized-mesh tile decoded by HERE's @here/quantized-mesh-decoder and compared with the DEM's
# heights (check_decoded_heights), and every 3D Tiles glb, plain and EXT_meshopt_compression,
# through the Khronos glTF-Validator (0 errors, 0 warnings; meshopt decoded first).
# Inputs: EXPORT (terrain-export), MAKE_DEM (terrain-make-dem), CHECK (check_decoded_heights),
# NODE, NPM, NODE_DIR, WORK_DIR, SOURCE_DIR (tests/).
cmake_minimum_required(VERSION 3.22)

foreach(input EXPORT MAKE_DEM CHECK NODE NPM NODE_DIR WORK_DIR SOURCE_DIR)
    if(NOT ${input})
        message(FATAL_ERROR "RunTileConsumers.cmake needs -D${input}=...")
    endif()
endforeach()

include("${CMAKE_CURRENT_LIST_DIR}/InstallNodePackages.cmake")
terrain_install_node_packages("${NODE_DIR}" "${NPM}" @here/quantized-mesh-decoder@1.2.8
                              gltf-validator@2.0.0-dev.3.10 meshoptimizer@0.22.0)

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run)
    execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK_DIR}"
                    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
    string(STRIP "${out}" out)
    if(NOT result EQUAL 0)
        message(FATAL_ERROR "${ARGN} failed (${result}):\n${out}\n${err}")
    endif()
    message(STATUS "${out}")
endfunction()

# 700 x 700 samples of 30 m (21 km), a sea floor below 0 m with holes: three 3D Tiles levels and
# quantized-mesh down to level 12 with land, water and ground off the data.
run("${MAKE_DEM}" --size 700 --pixel 30 --relief 1400 --nodata-below -300 dem.tif)
run("${EXPORT}" --heightmap dem.tif --tiles qm --format quantized-mesh --water)
run("${EXPORT}" --heightmap dem.tif --tiles 3dtiles --water)
run("${EXPORT}" --heightmap dem.tif --tiles 3dtiles-compressed --compress --max-level 1)
# The same DEM read a window at a time from its tiles and overviews, as a raster bigger than
# memory is (terrain.streaming.enabled): its files go through the same decoder and validator
# (the height check compares with full-resolution samples, which coarse streamed levels are not
# made from, so it reads the in-memory export only).
set(streamed --set terrain.streaming.enabled=true)
run("${EXPORT}" --heightmap dem.tif --tiles qm-streamed --format quantized-mesh --water ${streamed})
run("${EXPORT}" --heightmap dem.tif --tiles 3dtiles-streamed --water ${streamed})

run("${CMAKE_COMMAND}" -E env "QUANTIZED_MESH_DECODER_DIR=${NODE_DIR}"
    "${NODE}" "${SOURCE_DIR}/tiles/decode_quantized_mesh.mjs" qm decoded.json)
run("${CHECK}" decoded.json dem.tif)
run("${CMAKE_COMMAND}" -E env "QUANTIZED_MESH_DECODER_DIR=${NODE_DIR}"
    "${NODE}" "${SOURCE_DIR}/tiles/decode_quantized_mesh.mjs" qm-streamed decoded-streamed.json)

file(GLOB_RECURSE glbs "${WORK_DIR}/3dtiles/*.glb" "${WORK_DIR}/3dtiles-compressed/*.glb"
     "${WORK_DIR}/3dtiles-streamed/*.glb")
list(LENGTH glbs count)
if(count LESS 10)
    message(FATAL_ERROR "expected the 3D Tiles exports to hold at least 10 glb tiles, found ${count}")
endif()
run("${CMAKE_COMMAND}" -E env "GLTF_VALIDATOR_DIR=${NODE_DIR}"
    "${NODE}" "${SOURCE_DIR}/gltf/validate.mjs" ${glbs})
