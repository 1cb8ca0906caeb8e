#pragma once

#include <terrain/Backend.hpp>
#include <terrain/Extent.hpp>
#include <terrain/Image.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace terrain {

namespace gl {
struct Functions;
}

// An OpenGL 3.3 core context on some back-end. libterrain loads every GL entry point through the
// context's getProcAddress into a table of its own, which makeCurrent() binds to the calling
// thread; so several contexts, even on different back-ends, live in one process.
//
// The "default framebuffer" is where a frame goes when no other target is given: the window for
// GlfwContext, an off-screen colour+depth target of the requested size for headless contexts.
class GlContext {
public:
    using ProcAddress = void (*)();

    virtual ~GlContext();
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    virtual Backend backend() const = 0;
    // Address of a GL entry point, or null when the driver lacks it.
    virtual ProcAddress getProcAddress(const char* name) const = 0;
    // Makes this context current on the calling thread and binds its function table.
    void makeCurrent();
    // Size of the default framebuffer in pixels.
    virtual Extent framebufferSize() const = 0;
    // GL name of the default framebuffer (0 for a window).
    virtual std::uint32_t defaultFramebuffer() const = 0;
    // Presents the frame (windows); headless contexts finish rendering instead.
    virtual void swapBuffers() = 0;
    // Resizes the default framebuffer (headless) or the window. Throws Error on a size < 1.
    virtual void resize(Extent size) = 0;

    // Waits until every GL command issued so far has completed (glFinish), for frame timing.
    void finish();

    // The default framebuffer's colour as an 8-bit RGBA image, top row first.
    Image readPixels();

    std::string rendererName() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string versionString() const; // GL_VERSION
    const gl::Functions& functions() const { return *m_functions; }

protected:
    GlContext();
    // Called by back-ends once their context is current: loads the function table, checks for
    // GL >= 3.3 and installs debug output. Throws Error naming what is missing.
    void finishCreation(bool debugOutput);
    virtual void makeCurrentImpl() = 0;
    // Forgets the thread's table if it is ours (back-ends call this before destroying).
    void releaseCurrentTable();
    // Whether this context was the last GlContext made current on the calling thread. Back-ends
    // sharing Mesa's dispatch (EGL and OSMesa) must rebind when another one came in between.
    bool wasLastCurrent() const;

private:
    std::unique_ptr<gl::Functions> m_functions;
};

} // namespace terrain
