#include <terrain/Backend.hpp>
#include <terrain/Error.hpp>

#include <string>

namespace terrain {

const char* toString(Backend backend) {
    switch (backend) {
    case Backend::Egl:
        return "egl";
    case Backend::OsMesa:
        return "osmesa";
    case Backend::Glfw:
        return "glfw";
    }
    return "unknown";
}

Backend parseBackend(std::string_view text) {
    if (text == "egl") {
        return Backend::Egl;
    }
    if (text == "osmesa") {
        return Backend::OsMesa;
    }
    if (text == "glfw") {
        return Backend::Glfw;
    }
    throw Error(ErrorCode::Gl,
                "GL back-end '" + std::string(text) + "' is unknown; use egl, osmesa or glfw");
}

std::vector<Backend> compiledBackends() {
    std::vector<Backend> backends;
#ifdef TERRAIN_HAVE_EGL
    backends.push_back(Backend::Egl);
#endif
#ifdef TERRAIN_HAVE_OSMESA
    backends.push_back(Backend::OsMesa);
#endif
#ifdef TERRAIN_HAVE_GLFW
    backends.push_back(Backend::Glfw);
#endif
    return backends;
}

} // namespace terrain
