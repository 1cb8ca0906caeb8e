# Exports every variant terrain-export can write and runs the Khronos glTF-Validator on each:
# 0 errors and 0 warnings required. The npm package is installed into the build tree once
# (NODE_DIR); CI needs network access to the npm registry for that first run.
# Inputs: EXPORT (terrain-export), NODE, NPM, NODE_DIR, WORK_DIR, SCRIPT (validate.mjs),
# SEED_ASSETS (optional folder with heightmap.bmp, terrain.bmp, water.bmp).
cmake_minimum_required(VERSION 3.22)

# gltf-validator checks the files; meshoptimizer's JavaScript decoder (the one three.js uses)
# decodes the EXT_meshopt_compression variants so that their decoded data is validated too.
foreach(package gltf-validator@2.0.0-dev.3.10 meshoptimizer@0.22.0)
    string(REGEX REPLACE "@[^@]*$" "" name "${package}")
    if(NOT EXISTS "${NODE_DIR}/node_modules/${name}/package.json")
        file(MAKE_DIRECTORY "${NODE_DIR}")
        execute_process(COMMAND "${NPM}" install --prefix "${NODE_DIR}" --no-audit --no-fund
                                --loglevel=error ${package}
                        RESULT_VARIABLE npm_result)
        if(NOT npm_result EQUAL 0)
            message(FATAL_ERROR "npm install ${package} into ${NODE_DIR} failed (${npm_result})")
        endif()
    endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# Each variant is "name|argument|argument|..." (| separates, since ; would split the list).
set(small "--set|terrain.island.width=65")
set(medium "--set|terrain.island.width=300")
set(waves "--water|--time|3.5|--set|water.grid=60|--set|water.waves=[{\"amplitude\":0.5,\"wavelength\":20},{\"amplitude\":0.2,\"direction\":[0,1],\"wavelength\":7}]")
set(variants
    "plain-glb|${small}|--out|plain.glb"
    "plain-gltf|${small}|--out|plain.gltf"
    "synced-glb|${small}|--sync|--out|synced.glb"
    "water-glb|${small}|${waves}|--out|water.glb"
    "water-gltf|${small}|${waves}|--out|water.gltf"
    "chunks-glb|${medium}|--out|chunks.glb"
    "quantized-glb|${medium}|--quantize|--out|quantized.glb"
    "quantized-water-gltf|${medium}|--quantize|${waves}|--out|quantized-water.gltf"
    "simplified-error-glb|${medium}|--max-error|0.02|--out|simplified-error.glb"
    "simplified-triangles-gltf|${medium}|--max-triangles|5000|--water|--out|simplified-triangles.gltf"
    "simplified-quantized-glb|${medium}|--max-error|0.02|--quantize|--out|simplified-quantized.glb"
    "lod-glb|${medium}|--lod|2|--water|--out|lod.glb"
    "region-gltf|${medium}|--region|2,3,9.5,8|--out|region.gltf"
    "untextured-glb|${small}|--no-textures|--water|--out|untextured.glb"
    "untextured-quantized-gltf|${medium}|--no-textures|--quantize|--water|--out|untextured-quantized.gltf"
    # EXT_meshopt_compression: validate.mjs also decodes these and validates the decoded asset;
    # the same exports without compression are the quantized variants above.
    "compressed-glb|${medium}|--compress|--out|compressed.glb"
    "compressed-water-gltf|${medium}|--compress|${waves}|--out|compressed-water.gltf"
    "compressed-wide-water-glb|${small}|--compress|--water|--set|water.grid=300|--out|compressed-wide-water.glb"
    "compressed-simplified-glb|${medium}|--max-error|0.02|--compress|--out|compressed-simplified.glb"
    "compressed-lod-untextured-gltf|${medium}|--lod|1|--no-textures|--compress|--water|--out|compressed-lod.gltf")
if(SEED_ASSETS AND EXISTS "${SEED_ASSETS}/heightmap.bmp")
    set(seed "--heightmap|${SEED_ASSETS}/heightmap.bmp|--set|terrain.colourTexture=\"${SEED_ASSETS}/terrain.bmp\"|--set|water.texture=\"${SEED_ASSETS}/water.bmp\"")
    list(APPEND variants
        "seed-textured-glb|${seed}|--water|--out|seed.glb"
        "seed-textured-quantized-gltf|${seed}|--water|--quantize|--out|seed-quantized.gltf"
        "seed-textured-compressed-glb|${seed}|--water|--compress|--out|seed-compressed.glb")
else()
    message(STATUS "seed assets not found at '${SEED_ASSETS}': textured seed variants skipped")
endif()

set(outputs)
foreach(variant IN LISTS variants)
    string(REPLACE "|" ";" parts "${variant}")
    list(GET parts 0 name)
    list(REMOVE_AT parts 0)
    set(arguments ${parts})
    execute_process(COMMAND "${EXPORT}" ${arguments}
                    WORKING_DIRECTORY "${WORK_DIR}"
                    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT result EQUAL 0)
        message(FATAL_ERROR "${name}: terrain-export ${arguments} failed (${result}):\n${out}${err}")
    endif()
    string(STRIP "${out}" out)
    message(STATUS "${name}: ${out}")
    list(FIND arguments --out at)
    math(EXPR at "${at} + 1")
    list(GET arguments ${at} file)
    list(APPEND outputs "${WORK_DIR}/${file}")
endforeach()

# Bad input: exit status 2, a one-line message, and the existing output left byte-identical.
file(SHA256 "${WORK_DIR}/plain.glb" before)
foreach(bad "--set|water.grid=0" "--heightmap|${WORK_DIR}/missing.png" "--region|-5,0,1,1")
    string(REPLACE "|" ";" arguments "${bad}")
    execute_process(COMMAND "${EXPORT}" ${arguments} --out plain.glb
                    WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE result ERROR_VARIABLE err)
    if(NOT result EQUAL 2 OR NOT err MATCHES "^terrain-export: ")
        message(FATAL_ERROR "terrain-export ${arguments}: expected exit 2 and a message, got ${result}: ${err}")
    endif()
endforeach()
file(SHA256 "${WORK_DIR}/plain.glb" after)
file(GLOB leftovers "${WORK_DIR}/.*tmp*")
if(NOT before STREQUAL after OR leftovers)
    message(FATAL_ERROR "a failed export changed plain.glb or left temporaries: ${leftovers}")
endif()

execute_process(COMMAND "${CMAKE_COMMAND}" -E env "GLTF_VALIDATOR_DIR=${NODE_DIR}"
                        "${NODE}" "${SCRIPT}" ${outputs}
                RESULT_VARIABLE result)
if(NOT result EQUAL 0)
    message(FATAL_ERROR "glTF-Validator reported errors or warnings (exit ${result})")
endif()
list(LENGTH outputs count)
message(STATUS "glTF-Validator: ${count} files, 0 errors, 0 warnings")
