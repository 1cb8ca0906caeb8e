# The programs docs/api.md quotes. Each is built with the project's warnings and run by ctest
# (label `examples`), so a quoted example that stops compiling or stops doing what the text says
# fails the suite; `example-snippets` fails when api.md no longer quotes the files verbatim.

set(TERRAIN_CPU_EXAMPLES camera configuration errors_logging export heightfields images lod
    real_terrain streaming tiles
    waves weather)
set(TERRAIN_GL_EXAMPLES components contexts scene)

foreach(name IN LISTS TERRAIN_CPU_EXAMPLES TERRAIN_GL_EXAMPLES)
    add_executable(example_${name} ${name}.cpp)
    target_link_libraries(example_${name} PRIVATE terrain terrain_warnings)
endforeach()

# Files the examples write (images, scene.json, .glb) go to the build tree.
set(TERRAIN_EXAMPLE_OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/output)
file(MAKE_DIRECTORY ${TERRAIN_EXAMPLE_OUTPUT})

foreach(name IN LISTS TERRAIN_CPU_EXAMPLES)
    add_test(NAME example-${name} COMMAND example_${name}
             WORKING_DIRECTORY ${TERRAIN_EXAMPLE_OUTPUT})
    set_tests_properties(example-${name} PROPERTIES LABELS "examples")
endforeach()

# GL examples run once per headless back-end, as the GL tests do; an absent back-end exits 77.
foreach(name IN LISTS TERRAIN_GL_EXAMPLES)
    foreach(backend egl osmesa)
        add_test(NAME example-${name}-${backend} COMMAND example_${name}
                 WORKING_DIRECTORY ${TERRAIN_EXAMPLE_OUTPUT})
        set_tests_properties(example-${name}-${backend} PROPERTIES LABELS "examples"
            ENVIRONMENT "TERRAIN_GL_BACKEND=${backend}" SKIP_RETURN_CODE 77)
    endforeach()
endforeach()

# The README's program has no checks of its own: it passes when it builds, runs without an
# exception and writes frame.png. It runs on each compiled-in back-end (it cannot skip).
add_executable(example_quickstart quickstart.cpp)
target_link_libraries(example_quickstart PRIVATE terrain terrain_warnings)
foreach(backend egl osmesa)
    string(TOUPPER ${backend} upper) # TERRAIN_HAVE_EGL, TERRAIN_HAVE_OSMESA
    if(TERRAIN_HAVE_${upper})
        add_test(NAME example-quickstart-${backend}
                 COMMAND ${CMAKE_COMMAND} -E chdir ${TERRAIN_EXAMPLE_OUTPUT}/quickstart-${backend}
                         $<TARGET_FILE:example_quickstart>)
        set_tests_properties(example-quickstart-${backend} PROPERTIES LABELS "examples"
            ENVIRONMENT "TERRAIN_GL_BACKEND=${backend}")
        file(MAKE_DIRECTORY ${TERRAIN_EXAMPLE_OUTPUT}/quickstart-${backend})
    endif()
endforeach()

find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME example-snippets
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/api_snippets.py --check)
set_tests_properties(example-snippets PROPERTIES LABELS "examples")
