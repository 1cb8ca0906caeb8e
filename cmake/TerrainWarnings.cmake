# Warnings for the project's own targets only (never for the packages it uses).
add_library(terrain_warnings INTERFACE)
target_compile_options(terrain_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wimplicit-fallthrough)
if(TERRAIN_WERROR)
    target_compile_options(terrain_warnings INTERFACE -Werror)
endif()
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # A unity build includes each source file into a batch file, so GCC takes an Impl class with an
    # anonymous-namespace member for one defined in a header (which could break the one-definition
    # rule across files); in the source file itself it is fine.
    target_compile_options(terrain_warnings INTERFACE -Wno-subobject-linkage)
endif()
