#include "gl/GlFunctions.hpp"

#include <cstring>

namespace terrain::gl {

namespace detail {
constinit thread_local const Functions* t_current = nullptr;
} // namespace detail

std::vector<std::string> loadFunctions(Functions& table, void (*(*load)(const char*, void*))(),
                                       void* user) {
    std::vector<std::string> missing;
#define TERRAIN_GL_FN(Type, name)                                                                  \
    table.name = reinterpret_cast<Type>(load(#name, user));                                        \
    if (table.name == nullptr) {                                                                   \
        missing.emplace_back(#name);                                                               \
    }
#define TERRAIN_GL_FN_OPTIONAL(Type, name) table.name = reinterpret_cast<Type>(load(#name, user));
#include "gl/GlFunctionList.inc"
#undef TERRAIN_GL_FN
#undef TERRAIN_GL_FN_OPTIONAL
    table.hasObjectLabel = table.glObjectLabel != nullptr;
    table.hasTimerQueries = table.glGenQueries != nullptr && table.glDeleteQueries != nullptr &&
                            table.glBeginQuery != nullptr && table.glEndQuery != nullptr &&
                            table.glGetQueryObjectiv != nullptr &&
                            table.glGetQueryObjectui64v != nullptr;
    table.robustnessResetStatus = table.glGetGraphicsResetStatus != nullptr
                                      ? table.glGetGraphicsResetStatus
                                      : table.glGetGraphicsResetStatusARB;
    table.hasDebugOutput =
        table.glDebugMessageCallback != nullptr && table.glDebugMessageControl != nullptr;
    return missing;
}

const std::vector<const char*>& requiredFunctionNames() {
    static const std::vector<const char*> names = {
#define TERRAIN_GL_FN(Type, name) #name,
#define TERRAIN_GL_FN_OPTIONAL(Type, name)
#include "gl/GlFunctionList.inc"
#undef TERRAIN_GL_FN
#undef TERRAIN_GL_FN_OPTIONAL
    };
    return names;
}

bool isLoaded(const Functions& table, const char* name) {
#define TERRAIN_GL_FN(Type, fn)                                                                    \
    if (std::strcmp(name, #fn) == 0) {                                                             \
        return table.fn != nullptr;                                                                \
    }
#define TERRAIN_GL_FN_OPTIONAL(Type, fn) TERRAIN_GL_FN(Type, fn)
#include "gl/GlFunctionList.inc"
#undef TERRAIN_GL_FN
#undef TERRAIN_GL_FN_OPTIONAL
    return false;
}

} // namespace terrain::gl
