# TERRAIN_FUZZ: libFuzzer targets in tests/fuzz (docs/fuzzing.md). Every target of the build is
# compiled with coverage instrumentation (fuzzer-no-link), AddressSanitizer and UBSan, so the
# fuzzer is guided by, and reports bad accesses in, the library code the targets call; only the
# targets link the fuzzer's main. libFuzzer ships with clang only, hence the compiler check.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TERRAIN_FUZZ needs clang (libFuzzer comes with it), not "
        "${CMAKE_CXX_COMPILER_ID}: configure with CC=clang CXX=clang++ in a new build folder, "
        "or run scripts/fuzz.sh")
endif()
if(NOT TERRAIN_BUILD_APPS)
    message(FATAL_ERROR "TERRAIN_FUZZ needs TERRAIN_BUILD_APPS=ON: the CLI fuzzers link the "
        "terrain-demo and terrain-export option parsers")
endif()
# -fno-sanitize-recover=all: the first UBSan report aborts, which libFuzzer records as a crash.
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)

# The targets link the demo's parser libraries, which are defined later; CMake resolves them
# when it generates.
add_subdirectory(tests/fuzz)
