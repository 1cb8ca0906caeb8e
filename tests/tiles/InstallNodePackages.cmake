# Installs the npm packages the tile tests' Node scripts use into a build-tree prefix, once:
# decode_quantized_mesh.mjs needs @here/quantized-mesh-decoder (run it with
# QUANTIZED_MESH_DECODER_DIR set to that prefix). The first run needs network access to the npm
# registry, as the glTF validation's does (tests/gltf/RunGltfValidation.cmake).
#
# From a cmake -P script: include() this file and call
#   terrain_install_node_packages("${NODE_DIR}" "${NPM}" ${TERRAIN_TILE_NODE_PACKAGES})
# or on its own:
#   cmake -DNODE_DIR=build/debug/node -DNPM=npm -P tests/tiles/InstallNodePackages.cmake
cmake_minimum_required(VERSION 3.22)

# Pinned, so a test does not change under us; each entry is name@version.
set(TERRAIN_TILE_NODE_PACKAGES "@here/quantized-mesh-decoder@1.2.8")

function(terrain_install_node_packages node_dir npm)
    foreach(package IN LISTS ARGN)
        # The name is all before the version's @ (a scoped name starts with one of its own).
        string(REGEX REPLACE "@[^@/]*$" "" name "${package}")
        if(name STREQUAL "" OR name STREQUAL package)
            message(FATAL_ERROR "npm package '${package}' has no @version")
        endif()
        if(NOT EXISTS "${node_dir}/node_modules/${name}/package.json")
            file(MAKE_DIRECTORY "${node_dir}")
            execute_process(COMMAND "${npm}" install --prefix "${node_dir}" --no-audit --no-fund
                                    --loglevel=error ${package}
                            RESULT_VARIABLE npm_result)
            if(NOT npm_result EQUAL 0)
                message(FATAL_ERROR
                        "npm install ${package} into ${node_dir} failed (${npm_result})")
            endif()
        endif()
    endforeach()
endfunction()

if(CMAKE_SCRIPT_MODE_FILE STREQUAL CMAKE_CURRENT_LIST_FILE)
    if(NOT NODE_DIR OR NOT NPM)
        message(FATAL_ERROR
                "usage: cmake -DNODE_DIR=<prefix> -DNPM=<npm> -P ${CMAKE_CURRENT_LIST_FILE}")
    endif()
    terrain_install_node_packages("${NODE_DIR}" "${NPM}" ${TERRAIN_TILE_NODE_PACKAGES})
endif()
