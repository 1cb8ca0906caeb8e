# Sources are grouped by layer; a folder per layer keeps the architecture visible:
# core (no GL) -> gl (context, loader, RAII objects) -> render -> export.
file(GLOB TERRAIN_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
file(GLOB TERRAIN_GL_SOURCES CONFIGURE_DEPENDS src/gl/*.cpp)
file(GLOB TERRAIN_RENDER_SOURCES CONFIGURE_DEPENDS src/render/*.cpp)
file(GLOB TERRAIN_EXPORT_SOURCES CONFIGURE_DEPENDS src/export/*.cpp)
file(GLOB TERRAIN_PUBLIC_HEADERS CONFIGURE_DEPENDS include/terrain/*.hpp)

# Shaders are real files in shaders/, embedded into the library at build time.
file(GLOB TERRAIN_SHADER_FILES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag
    ${PROJECT_SOURCE_DIR}/shaders/*.geom ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(TERRAIN_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/generated/EmbeddedShaders.cpp)
add_custom_command(
    OUTPUT ${TERRAIN_EMBEDDED_SHADERS}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${TERRAIN_EMBEDDED_SHADERS} "-DINPUTS=${TERRAIN_SHADER_FILES}"
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
    DEPENDS ${TERRAIN_SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
    COMMENT "Embedding ${CMAKE_CURRENT_LIST_DIR}/../shaders"
    VERBATIM)

# The call-through macros for the GL function table are generated from the one list of entry points.
set(TERRAIN_GL_LIST ${CMAKE_CURRENT_SOURCE_DIR}/src/gl/GlFunctionList.inc)
set(TERRAIN_GL_MACROS ${CMAKE_CURRENT_BINARY_DIR}/generated/gl/GlCallMacros.inc)
add_custom_command(
    OUTPUT ${TERRAIN_GL_MACROS}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${TERRAIN_GL_LIST} -DOUTPUT=${TERRAIN_GL_MACROS}
            -P ${PROJECT_SOURCE_DIR}/cmake/GenerateGlMacros.cmake
    DEPENDS ${TERRAIN_GL_LIST} ${PROJECT_SOURCE_DIR}/cmake/GenerateGlMacros.cmake
    VERBATIM)

add_library(terrain STATIC
    ${TERRAIN_CORE_SOURCES} ${TERRAIN_GL_SOURCES} ${TERRAIN_RENDER_SOURCES} ${TERRAIN_EXPORT_SOURCES}
    ${TERRAIN_PUBLIC_HEADERS} ${TERRAIN_EMBEDDED_SHADERS} ${TERRAIN_GL_MACROS})
add_library(terrain::terrain ALIAS terrain)
# In a unity build (the sanitizer trees, CMAKE_UNITY_BUILD) these stay files of their own: they
# include the window systems' GL headers or define the GL function table, which the call-through
# macros of gl/Gl.hpp, included by an earlier file of the same batch, would rewrite.
set_source_files_properties(src/gl/GlFunctions.cpp src/gl/EglContext.cpp src/gl/GlfwContext.cpp
    src/gl/OsMesaContext.cpp src/gl/Backend.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_target_properties(terrain PROPERTIES POSITION_INDEPENDENT_CODE ON)

target_include_directories(terrain
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(terrain
    PUBLIC glm::glm
    PRIVATE $<BUILD_INTERFACE:terrain_warnings> PkgConfig::OpenImageIO GDAL::GDAL nlohmann_json::nlohmann_json
            TinyGLTF::TinyGLTF meshoptimizer::meshoptimizer Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(terrain PRIVATE
    $<$<BOOL:${TERRAIN_HAVE_EGL}>:TERRAIN_HAVE_EGL=1>
    $<$<BOOL:${TERRAIN_HAVE_OSMESA}>:TERRAIN_HAVE_OSMESA=1>
    $<$<BOOL:${TERRAIN_HAVE_GLFW}>:TERRAIN_HAVE_GLFW=1>)
# Only the window-system libraries are linked; GL entry points come from get-proc-address.
if(TERRAIN_HAVE_EGL)
    # libEGL alone: the OpenGL::EGL target would also pull in libOpenGL, whose symbols the
    # library never uses (GL comes through eglGetProcAddress).
    target_link_libraries(terrain PRIVATE $<BUILD_INTERFACE:${OPENGL_egl_LIBRARY}> $<INSTALL_INTERFACE:EGL>)
    target_include_directories(terrain PRIVATE ${OPENGL_EGL_INCLUDE_DIRS})
endif()
if(TERRAIN_HAVE_OSMESA)
    target_link_libraries(terrain PRIVATE PkgConfig::OSMesa)
endif()
if(TERRAIN_HAVE_GLFW)
    target_link_libraries(terrain PRIVATE glfw)
    target_compile_definitions(terrain PRIVATE GLFW_INCLUDE_NONE)
endif()
