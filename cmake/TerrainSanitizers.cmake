# TERRAIN_SANITIZE: AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer for every
# target of the build, tests and tools included, so that a report names our frames wherever the
# bad access starts. -fno-sanitize-recover=all makes the first UBSan report abort the program:
# a test then fails instead of printing a warning and passing. scripts/sanitize.sh runs the suite
# with the suppressions in tests/sanitizers/.
if(TERRAIN_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
    # The instrumentation makes GCC 12 report -Wmaybe-uninitialized inside libstdc++ itself
    # (std::function moved in std::regex's automaton), and GCC's manual advises against -Werror
    # with sanitizers for this reason. The ci preset keeps the warning, as an error, for our code.
    target_compile_options(terrain_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

# TERRAIN_SANITIZE_THREAD: ThreadSanitizer instead, for the tests whose code runs threads
# (scripts/tsan.sh). It cannot be combined with AddressSanitizer.
option(TERRAIN_SANITIZE_THREAD "Build with ThreadSanitizer (scripts/tsan.sh)" OFF)
if(TERRAIN_SANITIZE_THREAD)
    if(TERRAIN_SANITIZE)
        message(FATAL_ERROR "TERRAIN_SANITIZE_THREAD and TERRAIN_SANITIZE cannot be combined")
    endif()
    add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
    add_link_options(-fsanitize=thread)
    target_compile_options(terrain_warnings INTERFACE -Wno-maybe-uninitialized)
endif()
