#include <terrain/Error.hpp>
#include <terrain/GlContext.hpp>
#include <terrain/Log.hpp>

#include "gl/Gl.hpp"

#include <cstdlib>
#include <string>

namespace terrain {
namespace {

void (*loadThrough(const char* name, void* context))() {
    return static_cast<const GlContext*>(context)->getProcAddress(name);
}

const char* errorName(GLenum error) {
    switch (error) {
    case GL_INVALID_ENUM:
        return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
        return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
        return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
        return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
        return "GL_OUT_OF_MEMORY";
    default:
        return "an unknown GL error";
    }
}

} // namespace

// Where the driver's debug messages arrive; errors are counted on the context they came from.
struct GlErrorSink {
    static void APIENTRY message(GLenum source, GLenum type, GLuint id, GLenum severity,
                                 GLsizei length, const GLchar* text, const void* user) {
        std::string line = "GL debug (id " + std::to_string(id) + "): ";
        line.append(text, length < 0 ? std::char_traits<char>::length(text) : std::size_t(length));
        if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) {
            // A shader that does not compile throws an Error carrying the same log.
            log(LogLevel::Debug, line);
            return;
        }
        if (type == GL_DEBUG_TYPE_ERROR) {
            // The context registered itself as the callback's user pointer.
            const_cast<GlContext*>(static_cast<const GlContext*>(user))->recordGlError(line);
            return;
        }
        log(severity == GL_DEBUG_SEVERITY_HIGH     ? LogLevel::Error
            : severity == GL_DEBUG_SEVERITY_MEDIUM ? LogLevel::Warning
                                                   : LogLevel::Debug,
            line);
    }
};

namespace {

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

void GlContext::setShaderVariants(bool on) {
    m_functions->shaderVariants = on;
}

bool GlContext::shaderVariants() const {
    return m_functions->shaderVariants;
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
        throw Error(ErrorCode::Gl, who + ": the driver lacks " + std::to_string(missing.size()) +
                                       " required GL 3.3 entry points (" + list +
                                       (missing.size() > 8 ? ", ..." : "") + ")");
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
        throw Error(ErrorCode::Gl, who + ": OpenGL 3.3 core is required, the driver gives " + got);
    }
    // Resets are reported only to a context made with GL_LOSE_CONTEXT_ON_RESET. The query is an
    // error on a driver without robustness; it runs before debug output is installed, and its
    // error is drained here.
    if (m_functions->robustnessResetStatus != nullptr) {
        GLint strategy = 0;
        glGetIntegerv(GL_RESET_NOTIFICATION_STRATEGY, &strategy);
        while (glGetError() != GL_NO_ERROR) {
        }
        if (strategy == GL_LOSE_CONTEXT_ON_RESET) {
            m_functions->resetStatus = m_functions->robustnessResetStatus;
        }
    }
    // TERRAIN_SHADER_VARIANTS=0: the programs that branch on uniforms (setShaderVariants), for
    // comparing the two without a rebuild.
    const char* variants = std::getenv("TERRAIN_SHADER_VARIANTS");
    m_functions->shaderVariants = variants == nullptr || std::string(variants) != "0";
    // TERRAIN_GL_POLL_ERRORS=1 takes the path of a driver without KHR_debug, so tests reach it.
    const char* poll = std::getenv("TERRAIN_GL_POLL_ERRORS");
    const bool forcePolling = poll != nullptr && std::string(poll) == "1";
    if (debugOutput && m_functions->hasDebugOutput && !forcePolling) {
        glEnable(GL_DEBUG_OUTPUT);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        glDebugMessageCallback(&GlErrorSink::message, this);
        glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0,
                              nullptr, GL_FALSE);
        m_errorWatch = ErrorWatch::DebugOutput;
    } else if (debugOutput) {
        m_errorWatch = ErrorWatch::Polling;
    }
}

void GlContext::recordGlError(std::string message) {
    ++m_glErrors;
    log(LogLevel::Error, message);
    m_lastGlError = std::move(message);
}

void GlContext::checkGlErrors(const char* where) {
    if (m_errorWatch != ErrorWatch::Polling) {
        return;
    }
    // glGetError returns one error flag at a time; a few at most are pending.
    for (int i = 0; i < 8; ++i) {
        const GLenum error = glGetError();
        if (error == GL_NO_ERROR) {
            return;
        }
        recordGlError(std::string("GL error after ") + where + ": " + errorName(error));
    }
}

void GlContext::checkAllocation(std::string_view what, std::uint64_t bytes,
                                std::string_view remedy) {
    bool outOfMemory = false;
    for (int i = 0; i < 8; ++i) {
        const GLenum error = glGetError();
        if (error == GL_NO_ERROR) {
            break;
        }
        outOfMemory = outOfMemory || error == GL_OUT_OF_MEMORY;
        // With KHR_debug the callback has counted it already.
        if (m_errorWatch == ErrorWatch::Polling) {
            recordGlError(std::string("GL error after allocating ") + std::string(what) + ": " +
                          errorName(error));
        }
    }
    if (outOfMemory) {
        throw Error(ErrorCode::LimitExceeded, "GL: the driver is out of memory for " +
                                                  std::string(what) + " (" +
                                                  std::to_string((bytes + (1u << 20) - 1) >> 20) +
                                                  " MiB); " + std::string(remedy));
    }
}

namespace {

const char* resetCause(GLenum status) {
    switch (status) {
    case GL_GUILTY_CONTEXT_RESET:
        return "this context caused it";
    case GL_INNOCENT_CONTEXT_RESET:
        return "another context caused it";
    default:
        return "the driver does not say why";
    }
}

} // namespace

bool GlContext::contextLost() {
    if (m_resetStatus != 0) {
        return true;
    }
    if (!m_functions || m_functions->resetStatus == nullptr) {
        return false;
    }
    if (!wasLastCurrent()) {
        makeCurrent(); // Scene::render asks right after making it current
    }
    const GLenum status = m_functions->resetStatus();
    if (status == GL_NO_ERROR) {
        return false;
    }
    m_resetStatus = status;
    log(LogLevel::Error, std::string("GL context (") + toString(backend()) +
                             ") was reset by the driver: " + resetCause(status));
    return true;
}

void GlContext::checkNotLost() {
    if (contextLost()) {
        throw Error(ErrorCode::ContextLost,
                    std::string("GL context (") + toString(backend()) +
                        ") was reset by the driver (" + resetCause(m_resetStatus) +
                        "): everything made in it is gone; make a new context and a new Scene");
    }
}

bool GlContext::detectsContextLoss() const {
    return m_functions && m_functions->resetStatus != nullptr;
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

namespace terrain::gl {

const Functions& functionsOf(const GlContext& context) {
    return *context.m_functions;
}

} // namespace terrain::gl
