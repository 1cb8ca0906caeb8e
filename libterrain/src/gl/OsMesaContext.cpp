#include <terrain/Error.hpp>
#include <terrain/OsMesaContext.hpp>

#include "gl/GlFunctions.hpp"

#ifdef TERRAIN_HAVE_OSMESA
// glcorearb.h (through gl/GlFunctions.hpp) comes first so osmesa.h keeps the GL 1.x types it
// needs; the call macros come after, so they do not rewrite osmesa.h's GL prototypes.
#include <GL/osmesa.h>
#endif

#include "gl/Gl.hpp"
#include "gl/OffscreenTarget.hpp"

#ifdef TERRAIN_HAVE_OSMESA

#include <vector>

namespace terrain {

struct OsMesaContext::Impl {
    OSMesaContext context = nullptr;
    // OSMesa needs a colour buffer to make a context current. Rendering goes to the off-screen
    // target like EGL's, so this buffer stays 1x1.
    std::vector<unsigned char> buffer = std::vector<unsigned char>(4);
};

OsMesaContext::OsMesaContext(const ContextDesc& desc)
    : m_impl(std::make_unique<Impl>()) {
    gl::checkTargetSize({desc.width, desc.height}, "OSMesa context");
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    m_impl->context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (m_impl->context == nullptr) {
        throw Error(ErrorCode::Gl,
                    "OSMesa: cannot create an OpenGL 3.3 core context (OSMesaCreateContextAttribs "
                    "failed; is Mesa's OSMesa built with core profile support?)");
    }
    try {
        makeCurrentImpl();
        finishCreation(desc.debug);
        createTarget({desc.width, desc.height});
    } catch (...) {
        releaseCurrentTable();
        OSMesaDestroyContext(m_impl->context);
        throw;
    }
}

OsMesaContext::~OsMesaContext() {
    try {
        makeCurrent();
        destroyTarget();
    } catch (const Error&) {
        // Nothing more can be freed without a current context.
    }
    releaseCurrentTable();
    OSMesaDestroyContext(m_impl->context);
}

void OsMesaContext::makeCurrentImpl() {
    if (OSMesaMakeCurrent(m_impl->context, m_impl->buffer.data(), GL_UNSIGNED_BYTE, 1, 1) !=
        GL_TRUE) {
        throw Error(ErrorCode::Gl, "OSMesa: OSMesaMakeCurrent failed");
    }
}

GlContext::ProcAddress OsMesaContext::getProcAddress(const char* name) const {
    return reinterpret_cast<ProcAddress>(OSMesaGetProcAddress(name));
}

} // namespace terrain

#else // !TERRAIN_HAVE_OSMESA

namespace terrain {

struct OsMesaContext::Impl {};

OsMesaContext::OsMesaContext(const ContextDesc&) {
    throw Error(ErrorCode::Gl,
                "OSMesa: libterrain was built without OSMesa (install libosmesa6-dev and rebuild)");
}
OsMesaContext::~OsMesaContext() = default;
void OsMesaContext::makeCurrentImpl() {}
GlContext::ProcAddress OsMesaContext::getProcAddress(const char*) const {
    return nullptr;
}

} // namespace terrain

#endif
