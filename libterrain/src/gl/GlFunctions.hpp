#pragma once

// The library's own GL function table. Only this header and gl/Gl.hpp include a GL header, and
// neither is public. GL_GLEXT_PROTOTYPES stays undefined so no GL symbol is ever linked directly:
// one build serves EGL, OSMesa and GLFW, each loading the table through its get-proc-address.
#include <GL/glcorearb.h>

#include <string>
#include <vector>

namespace terrain::gl {

struct Functions {
#define TERRAIN_GL_FN(Type, name) Type name = nullptr;
#define TERRAIN_GL_FN_OPTIONAL(Type, name) Type name = nullptr;
#include "gl/GlFunctionList.inc"
#undef TERRAIN_GL_FN
#undef TERRAIN_GL_FN_OPTIONAL

    int majorVersion = 0;
    int minorVersion = 0;
    bool hasDebugOutput = false;  // KHR_debug / GL 4.3 entry points resolved
    bool hasObjectLabel = false;  // glObjectLabel resolved
    bool hasTimerQueries = false; // the query entry points GL_TIME_ELAPSED needs resolved
    // glGetGraphicsResetStatus (GL 4.5) or its ARB form, whichever resolved, or null.
    PFNGLGETGRAPHICSRESETSTATUSPROC robustnessResetStatus = nullptr;
    // The same, but only where the context was made to be told of resets
    // (GL_RESET_NOTIFICATION_STRATEGY is GL_LOSE_CONTEXT_ON_RESET): set by GlContext once the
    // context is current. Null: resets go unseen.
    PFNGLGETGRAPHICSRESETSTATUSPROC resetStatus = nullptr;
    // GlContext::setShaderVariants: whether programs are compiled per combination of features.
    bool shaderVariants = true;
};

// Fills `table` through `load`; returns the names of required entry points that did not resolve.
std::vector<std::string> loadFunctions(Functions& table, void (*(*load)(const char*, void*))(),
                                       void* user);

// Names of every required and optional entry point, in table order (for tests and diagnostics).
const std::vector<const char*>& requiredFunctionNames();
// Whether the named entry (e.g. "glGenBuffers") is non-null in `table`.
bool isLoaded(const Functions& table, const char* name);

namespace detail {
// The table of the context current on this thread; set by GlContext::makeCurrent().
// constinit: statically initialised, so other files reach it without a TLS wrapper call (which
// UBSan also misreads as a null load).
extern constinit thread_local const Functions* t_current;
} // namespace detail

} // namespace terrain::gl
