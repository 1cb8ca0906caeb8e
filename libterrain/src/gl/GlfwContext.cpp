#include <terrain/Error.hpp>
#include <terrain/GlfwContext.hpp>

#include "gl/Gl.hpp"

#ifdef TERRAIN_HAVE_GLFW
#include <GLFW/glfw3.h>

#include <mutex>
#include <string>

namespace terrain {
namespace {

// glfwInit/glfwTerminate are process-wide: the library counts its windows and terminates GLFW
// with the last one. The last GLFW error is kept for error messages.
std::mutex g_glfwMutex;
int g_glfwWindows = 0;
thread_local std::string t_lastGlfwError;

void recordError(int code, const char* description) {
    t_lastGlfwError = std::string(description) + " (GLFW error 0x" + [code] {
        char text[16];
        std::snprintf(text, sizeof text, "%X", unsigned(code));
        return std::string(text);
    }() + ")";
}

Key translateKey(int key) {
    switch (key) {
    case GLFW_KEY_W:
        return Key::W;
    case GLFW_KEY_A:
        return Key::A;
    case GLFW_KEY_S:
        return Key::S;
    case GLFW_KEY_D:
        return Key::D;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
        return Key::Minus;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
        return Key::Plus;
    case GLFW_KEY_N:
        return Key::N;
    case GLFW_KEY_L:
        return Key::L;
    case GLFW_KEY_M:
        return Key::M;
    case GLFW_KEY_F:
        return Key::F;
    case GLFW_KEY_P:
        return Key::P;
    case GLFW_KEY_R:
        return Key::R;
    case GLFW_KEY_H:
        return Key::H;
    case GLFW_KEY_F1:
        return Key::F1;
    case GLFW_KEY_ESCAPE:
        return Key::Escape;
    default:
        return Key::Unknown;
    }
}

int glfwKeyOf(Key key) {
    switch (key) {
    case Key::W:
        return GLFW_KEY_W;
    case Key::A:
        return GLFW_KEY_A;
    case Key::S:
        return GLFW_KEY_S;
    case Key::D:
        return GLFW_KEY_D;
    case Key::Minus:
        return GLFW_KEY_MINUS;
    case Key::Plus:
        return GLFW_KEY_EQUAL;
    case Key::N:
        return GLFW_KEY_N;
    case Key::L:
        return GLFW_KEY_L;
    case Key::M:
        return GLFW_KEY_M;
    case Key::F:
        return GLFW_KEY_F;
    case Key::P:
        return GLFW_KEY_P;
    case Key::R:
        return GLFW_KEY_R;
    case Key::H:
        return GLFW_KEY_H;
    case Key::F1:
        return GLFW_KEY_F1;
    case Key::Escape:
        return GLFW_KEY_ESCAPE;
    case Key::Unknown:
        break;
    }
    return GLFW_KEY_UNKNOWN;
}

GlfwContext* ownerOf(GLFWwindow* window) {
    return static_cast<GlfwContext*>(glfwGetWindowUserPointer(window));
}

} // namespace

struct GlfwContext::Impl {
    GLFWwindow* window = nullptr;
    bool fullscreen = false;
    int windowedX = 0;
    int windowedY = 0;
    int windowedWidth = 0;
    int windowedHeight = 0;
};

GlfwContext::GlfwContext(const ContextDesc& desc)
    : m_impl(std::make_unique<Impl>()) {
    if (desc.width < 1 || desc.height < 1) {
        throw Error(ErrorCode::Gl, "GLFW window: size " + std::to_string(desc.width) + "x" +
                                       std::to_string(desc.height) + " is invalid");
    }
    {
        std::lock_guard lock(g_glfwMutex);
        glfwSetErrorCallback(&recordError);
        if (g_glfwWindows == 0 && glfwInit() != GLFW_TRUE) {
            throw Error(ErrorCode::Gl,
                        "GLFW: cannot open a window: " + t_lastGlfwError +
                            "; without a display, use a headless context (EGL or OSMesa)");
        }
        ++g_glfwWindows;
    }
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, desc.debug ? GLFW_TRUE : GLFW_FALSE);
    // Told of resets (GlContext::contextLost) where the driver offers it; ignored where not.
    glfwWindowHint(GLFW_CONTEXT_ROBUSTNESS, GLFW_LOSE_CONTEXT_ON_RESET);
    glfwWindowHint(GLFW_VISIBLE, desc.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_RESIZABLE, desc.resizable ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 8);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_TRUE);
    m_impl->window =
        glfwCreateWindow(desc.width, desc.height, desc.title.c_str(), nullptr, nullptr);
    if (m_impl->window == nullptr) {
        const std::string why = t_lastGlfwError;
        std::lock_guard lock(g_glfwMutex);
        if (--g_glfwWindows == 0) {
            glfwTerminate();
        }
        throw Error(ErrorCode::Gl, "GLFW: cannot create an OpenGL 3.3 core window: " + why);
    }
    glfwSetWindowUserPointer(m_impl->window, this);
    glfwSetKeyCallback(m_impl->window, [](GLFWwindow* w, int key, int, int action, int) {
        GlfwContext* self = ownerOf(w);
        if (self->onKey) {
            const KeyAction a = action == GLFW_PRESS    ? KeyAction::Press
                                : action == GLFW_REPEAT ? KeyAction::Repeat
                                                        : KeyAction::Release;
            self->onKey(translateKey(key), a);
        }
    });
    glfwSetCursorPosCallback(m_impl->window, [](GLFWwindow* w, double x, double y) {
        if (GlfwContext* self = ownerOf(w); self->onCursor) {
            self->onCursor(x, y);
        }
    });
    glfwSetScrollCallback(m_impl->window, [](GLFWwindow* w, double, double dy) {
        if (GlfwContext* self = ownerOf(w); self->onScroll) {
            self->onScroll(dy);
        }
    });
    glfwSetFramebufferSizeCallback(m_impl->window, [](GLFWwindow* w, int width, int height) {
        if (GlfwContext* self = ownerOf(w); self->onFramebufferResize) {
            self->onFramebufferResize({width, height});
        }
    });
    try {
        makeCurrentImpl();
        glfwSwapInterval(desc.vsync ? 1 : 0);
        finishCreation(desc.debug);
    } catch (...) {
        releaseCurrentTable();
        glfwDestroyWindow(m_impl->window);
        std::lock_guard lock(g_glfwMutex);
        if (--g_glfwWindows == 0) {
            glfwTerminate();
        }
        throw;
    }
}

GlfwContext::~GlfwContext() {
    releaseCurrentTable();
    glfwDestroyWindow(m_impl->window);
    std::lock_guard lock(g_glfwMutex);
    if (--g_glfwWindows == 0) {
        glfwTerminate();
    }
}

void GlfwContext::makeCurrentImpl() {
    glfwMakeContextCurrent(m_impl->window);
}

GlContext::ProcAddress GlfwContext::getProcAddress(const char* name) const {
    return glfwGetProcAddress(name);
}

Extent GlfwContext::framebufferSize() const {
    Extent size;
    glfwGetFramebufferSize(m_impl->window, &size.width, &size.height);
    return size;
}

void GlfwContext::swapBuffers() {
    glfwSwapBuffers(m_impl->window);
}

void GlfwContext::resize(Extent size) {
    if (size.width < 1 || size.height < 1) {
        throw Error(ErrorCode::Gl, "GLFW window resize: size " + std::to_string(size.width) + "x" +
                                       std::to_string(size.height) + " is invalid");
    }
    glfwSetWindowSize(m_impl->window, size.width, size.height);
}

void GlfwContext::pollEvents() {
    glfwPollEvents();
}

bool GlfwContext::shouldClose() const {
    return glfwWindowShouldClose(m_impl->window) == GLFW_TRUE;
}

void GlfwContext::requestClose() {
    glfwSetWindowShouldClose(m_impl->window, GLFW_TRUE);
}

void GlfwContext::toggleFullscreen() {
    Impl& s = *m_impl;
    if (!s.fullscreen) {
        GLFWmonitor* monitor = glfwGetPrimaryMonitor();
        const GLFWvidmode* mode = monitor != nullptr ? glfwGetVideoMode(monitor) : nullptr;
        if (mode == nullptr) {
            return; // no monitor to go fullscreen on; stay windowed
        }
        glfwGetWindowPos(s.window, &s.windowedX, &s.windowedY);
        glfwGetWindowSize(s.window, &s.windowedWidth, &s.windowedHeight);
        glfwSetWindowMonitor(s.window, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
        s.fullscreen = true;
    } else {
        glfwSetWindowMonitor(s.window, nullptr, s.windowedX, s.windowedY, s.windowedWidth,
                             s.windowedHeight, GLFW_DONT_CARE);
        s.fullscreen = false;
    }
}

bool GlfwContext::isFullscreen() const {
    return m_impl->fullscreen;
}

bool GlfwContext::isKeyDown(Key key) const {
    const int code = glfwKeyOf(key);
    if (code == GLFW_KEY_UNKNOWN) {
        return false;
    }
    if (key == Key::Plus && glfwGetKey(m_impl->window, GLFW_KEY_KP_ADD) == GLFW_PRESS) {
        return true;
    }
    if (key == Key::Minus && glfwGetKey(m_impl->window, GLFW_KEY_KP_SUBTRACT) == GLFW_PRESS) {
        return true;
    }
    return glfwGetKey(m_impl->window, code) == GLFW_PRESS;
}

void* GlfwContext::nativeWindow() const {
    return m_impl->window;
}

void GlfwContext::setCursorCaptured(bool captured) {
    glfwSetInputMode(m_impl->window, GLFW_CURSOR,
                     captured ? GLFW_CURSOR_DISABLED : GLFW_CURSOR_NORMAL);
}

} // namespace terrain

#else // !TERRAIN_HAVE_GLFW

namespace terrain {

struct GlfwContext::Impl {};

GlfwContext::GlfwContext(const ContextDesc&) {
    throw Error(ErrorCode::Gl,
                "GLFW: libterrain was built without GLFW (install libglfw3-dev and rebuild)");
}
GlfwContext::~GlfwContext() = default;
void GlfwContext::makeCurrentImpl() {}
GlContext::ProcAddress GlfwContext::getProcAddress(const char*) const {
    return nullptr;
}
Extent GlfwContext::framebufferSize() const {
    return {};
}
void GlfwContext::swapBuffers() {}
void GlfwContext::resize(Extent) {}
void GlfwContext::pollEvents() {}
bool GlfwContext::shouldClose() const {
    return true;
}
void GlfwContext::requestClose() {}
void GlfwContext::toggleFullscreen() {}
bool GlfwContext::isFullscreen() const {
    return false;
}
bool GlfwContext::isKeyDown(Key) const {
    return false;
}
void GlfwContext::setCursorCaptured(bool) {}
void* GlfwContext::nativeWindow() const {
    return nullptr;
}

} // namespace terrain

#endif
