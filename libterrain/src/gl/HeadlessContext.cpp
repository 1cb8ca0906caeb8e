#include <terrain/EglContext.hpp>
#include <terrain/Error.hpp>
#include <terrain/GlfwContext.hpp>
#include <terrain/HeadlessContext.hpp>
#include <terrain/OsMesaContext.hpp>

#include <cstdlib>
#include <string>

namespace terrain {

std::unique_ptr<GlContext> createContext(Backend backend, const ContextDesc& desc) {
    switch (backend) {
    case Backend::Egl:
        return std::make_unique<EglContext>(desc);
    case Backend::OsMesa:
        return std::make_unique<OsMesaContext>(desc);
    case Backend::Glfw:
        return std::make_unique<GlfwContext>(desc);
    }
    throw Error(ErrorCode::InvalidValue, "unknown GL back-end");
}

std::unique_ptr<GlContext> createHeadlessContext(const ContextDesc& desc) {
    if (const char* forced = std::getenv("TERRAIN_GL_BACKEND");
        forced != nullptr && *forced != '\0') {
        const Backend backend = parseBackend(forced);
        try {
            return createContext(backend, desc);
        } catch (const Error& error) {
            throw Error(ErrorCode::Gl, std::string("no GL context: TERRAIN_GL_BACKEND=") + forced +
                                           " was tried and failed: " + error.what());
        }
    }
    std::string failures;
    for (Backend backend : {Backend::Egl, Backend::OsMesa}) {
        try {
            return createContext(backend, desc);
        } catch (const Error& error) {
            // A request that cannot be met as asked (an EGL device that is not there) is the
            // caller's to fix, not a reason to render elsewhere.
            if (error.code() == ErrorCode::InvalidValue) {
                throw;
            }
            failures += std::string("\n  ") + toString(backend) + ": " + error.what();
        }
    }
    throw Error(ErrorCode::Gl, "no headless GL context could be created; tried:" + failures);
}

} // namespace terrain
