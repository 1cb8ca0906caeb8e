#pragma once

#include <terrain/ContextDesc.hpp>
#include <terrain/GlContext.hpp>
#include <terrain/Key.hpp>

#include <functional>
#include <memory>

namespace terrain {

// A window with an OpenGL 3.3 core context (GLFW). Needs a display; without one the constructor
// throws Error saying so (use createHeadlessContext instead).
class GlfwContext final : public GlContext {
public:
    explicit GlfwContext(const ContextDesc& desc = {});
    ~GlfwContext() override;

    Backend backend() const override { return Backend::Glfw; }
    ProcAddress getProcAddress(const char* name) const override;
    Extent framebufferSize() const override;
    std::uint32_t defaultFramebuffer() const override { return 0; }
    void swapBuffers() override;
    // Resizes the window (in windowed mode).
    void resize(Extent size) override;

    // Processes pending window events, calling the handlers below.
    void pollEvents();
    bool shouldClose() const;
    void requestClose();
    // Switches between windowed and fullscreen on the primary monitor (glfwSetWindowMonitor);
    // leaving fullscreen restores the previous window position and size.
    void toggleFullscreen();
    bool isFullscreen() const;
    bool isKeyDown(Key key) const;
    // Hides the cursor and reports unbounded motion (mouse look).
    void setCursorCaptured(bool captured);
    // The GLFWwindow*, for libraries that attach to the window themselves (Dear ImGui's GLFW
    // back-end); null when libterrain was built without GLFW.
    void* nativeWindow() const;

    std::function<void(Key, KeyAction)> onKey;
    std::function<void(double x, double y)> onCursor; // cursor position in screen pixels
    std::function<void(double dy)> onScroll;          // vertical scroll offset
    std::function<void(Extent)> onFramebufferResize;  // new framebuffer size in pixels

private:
    void makeCurrentImpl() override;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace terrain
