# libFuzzer targets, one per input surface (docs/fuzzing.md). scripts/fuzz.sh builds and runs
# them on the seed corpus in corpus/<target>/.
function(terrain_add_fuzzer name source)
    add_executable(${name} ${source} FuzzSupport.cpp)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE ${ARGN} terrain terrain_warnings)
    list(APPEND TERRAIN_FUZZERS ${name})
    set(TERRAIN_FUZZERS ${TERRAIN_FUZZERS} PARENT_SCOPE)
endfunction()

terrain_add_fuzzer(fuzz_heightfield_image HeightfieldImageFuzzer.cpp)
terrain_add_fuzzer(fuzz_heightfield_gdal HeightfieldGdalFuzzer.cpp GDAL::GDAL)
terrain_add_fuzzer(fuzz_scene_json SceneJsonFuzzer.cpp)
terrain_add_fuzzer(fuzz_demo_cli DemoCliFuzzer.cpp terrain_demo_options)
terrain_add_fuzzer(fuzz_export_cli ExportCliFuzzer.cpp terrain_export_options)

# `cmake --build DIR --target fuzzers` builds all of them and nothing else.
add_custom_target(fuzzers DEPENDS ${TERRAIN_FUZZERS})
