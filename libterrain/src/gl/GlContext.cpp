#include <terrain/Error.hpp>
#include <terrain/GlContext.hpp>
#include <terrain/Log.hpp>

#include "gl/Gl.hpp"

#include <string>

namespace terrain {
namespace {

void (*loadThrough(const char* name, void* context))() {
    return static_cast<const GlContext*>(context)->getProcAddress(name);
}

void APIENTRY debugMessage(GLenum /*source*/, GLenum type, GLuint id, GLenum severity,
                           GLsizei length, const GLchar* message, const void* /*user*/) {
    LogLevel level = LogLevel::Debug;
    if (severity == GL_DEBUG_SEVERITY_HIGH || type == GL_DEBUG_TYPE_ERROR) {
        level = LogLevel::Error;
    } else if (severity == GL_DEBUG_SEVERITY_MEDIUM) {
        level = LogLevel::Warning;
    }
    std::string text = "GL debug (id " + std::to_string(id) + "): ";
    text.append(message,
                length < 0 ? std::char_traits<char>::length(message) : std::size_t(length));
    log(level, text);
}

std::string glString(GLenum name) {
    const auto* text = reinterpret_cast<const char*>(glGetString(name));
    return text != nullptr ? std::string(text) : std::string();
}

} // namespace

namespace {
thread_local const GlContext* t_lastCurrent = nullptr;
}

GlContext::GlContext() = default;

GlContext::~GlContext() {
    if (t_lastCurrent == this) {
        t_lastCurrent = nullptr;
    }
}

void GlContext::makeCurrent() {
    makeCurrentImpl();
    t_lastCurrent = this;
    if (m_functions) {
        gl::detail::t_current = m_functions.get();
    }
}

bool GlContext::wasLastCurrent() const {
    return t_lastCurrent == this;
}

void GlContext::releaseCurrentTable() {
    if (gl::detail::t_current == m_functions.get()) {
        gl::detail::t_current = nullptr;
    }
    if (t_lastCurrent == this) {
        t_lastCurrent = nullptr;
    }
}

void GlContext::finishCreation(bool debugOutput) {
    auto table = std::make_unique<gl::Functions>();
    const std::vector<std::string> missing = gl::loadFunctions(*table, &loadThrough, this);
    const std::string who = std::string("GL context (") + toString(backend()) + ")";
    if (!missing.empty()) {
        std::string list;
        for (std::size_t i = 0; i < missing.size() && i < 8; ++i) {
            list += (i ? ", " : "") + missing[i];
        }
        throw Error(who + ": the driver lacks " + std::to_string(missing.size()) +
                    " required GL 3.3 entry points (" + list + (missing.size() > 8 ? ", ..." : "") +
                    ")");
    }
    m_functions = std::move(table);
    gl::detail::t_current = m_functions.get();
    glGetIntegerv(GL_MAJOR_VERSION, &m_functions->majorVersion);
    glGetIntegerv(GL_MINOR_VERSION, &m_functions->minorVersion);
    const int version = m_functions->majorVersion * 10 + m_functions->minorVersion;
    if (version < 33) {
        const std::string got = glString(GL_VERSION);
        releaseCurrentTable();
        m_functions.reset();
        throw Error(who + ": OpenGL 3.3 core is required, the driver gives " + got);
    }
    if (debugOutput && m_functions->hasDebugOutput) {
        glEnable(GL_DEBUG_OUTPUT);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        glDebugMessageCallback(&debugMessage, nullptr);
        glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0,
                              nullptr, GL_FALSE);
    }
}

void GlContext::finish() {
    makeCurrent();
    glFinish();
}

Image GlContext::readPixels() {
    makeCurrent();
    const Extent size = framebufferSize();
    Image image(size.width, size.height, 4, PixelType::U8);
    GLint previous = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, defaultFramebuffer());
    glReadBuffer(defaultFramebuffer() == 0 ? GL_BACK : GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size.width, size.height, GL_RGBA, GL_UNSIGNED_BYTE, image.bytes().data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(previous));
    return image.flippedVertically();
}

std::string GlContext::rendererName() const {
    return glString(GL_RENDERER);
}

std::string GlContext::versionString() const {
    return glString(GL_VERSION);
}

} // namespace terrain
