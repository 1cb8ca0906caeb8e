# Warnings for the project's own targets only (never for the packages it uses).
add_library(terrain_warnings INTERFACE)
target_compile_options(terrain_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wimplicit-fallthrough)
if(TERRAIN_WERROR)
    target_compile_options(terrain_warnings INTERFACE -Werror)
endif()
