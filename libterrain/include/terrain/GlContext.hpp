#pragma once

#include <terrain/Backend.hpp>
#include <terrain/Extent.hpp>
#include <terrain/Image.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace terrain {

class GlContext;
namespace gl {
struct Functions;
// The context's GL function table (libterrain/src/gl/GlFunctions.hpp): for the library's own
// GL layer and its tests; applications use GL through their own loader.
const Functions& functionsOf(const GlContext& context);
} // namespace gl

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
    // Presents the frame (windows); headless contexts flush the commands (the frame stays in
    // the default framebuffer; finish() waits for it).
    virtual void swapBuffers() = 0;
    // Resizes the default framebuffer (headless) or the window. Throws Error on a size < 1.
    virtual void resize(Extent size) = 0;

    // Waits until every GL command issued so far has completed (glFinish), for frame timing.
    void finish();

    // The default framebuffer's colour as an 8-bit RGBA image, top row first.
    Image readPixels();

    std::string rendererName() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string versionString() const; // GL_VERSION

    // GL errors on this context since it was made, with ContextDesc::debug on: reported by the
    // driver through KHR_debug as they happen, or, where the driver lacks it, found by
    // checkGlErrors (which Scene calls after every pass). Each is logged too. The GL tests fail
    // on any. 0 and "" with debug off.
    std::uint64_t glErrorCount() const { return m_glErrors; }
    const std::string& lastGlError() const { return m_lastGlError; }
    // With debug on and no KHR_debug: drains glGetError, counting and logging each error with
    // `where` (the pass) in its message. Otherwise nothing (the callback has counted already).
    void checkGlErrors(const char* where);
    // After an allocation whose size a caller chose (a heightfield's texture, the streamed tile
    // array): throws Error (LimitExceeded) naming `what`, its size and `remedy` when the driver
    // ran out of memory for it, so a budget the GPU cannot hold is an error, not frames drawn
    // from an empty texture. Drains the pending GL errors; others are counted as checkGlErrors
    // counts them. The context stays usable.
    void checkAllocation(std::string_view what, std::uint64_t bytes, std::string_view remedy);

    // Whether the driver has reset this context (a GPU hang or fault, a driver update, a switch
    // of GPUs): every object made in it is gone and nothing drawn shows; the context and all
    // made in it must be made again. Asked of the driver through GL robustness (GL 4.5, ARB or
    // KHR_robustness), which tells only a context made to be told: EGL and GLFW contexts ask for
    // that where the driver offers it (detectsContextLoss). Once true, stays true. Makes the
    // context current if another GlContext was made current since.
    bool contextLost();
    // Throws Error (ContextLost) naming the back-end and the kind of reset when contextLost().
    // Scene::render calls it each frame.
    void checkNotLost();
    // Whether this context can ever report a loss (false: OSMesa, or a driver without
    // robustness; a reset then goes unseen).
    bool detectsContextLoss() const;

    // Whether the library compiles its programs for the features each draw uses (the default):
    // a feature that is off, or an alternative not taken, is compiled out rather than branched
    // over at run time. Software rasterisers such as llvmpipe pay for both sides of a branch on
    // a uniform, so this takes 9-26% off the default frames there (docs/performance.md); on
    // a GPU it changes little. Off: one program per pass serves every combination, and turning
    // a feature on or off compiles nothing. Takes effect at the next draw. A new context starts
    // with variants on unless the environment has TERRAIN_SHADER_VARIANTS=0.
    void setShaderVariants(bool on);
    bool shaderVariants() const;

protected:
    friend const gl::Functions& gl::functionsOf(const GlContext& context);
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
    friend struct GlErrorSink;
    void recordGlError(std::string message);

    std::unique_ptr<gl::Functions> m_functions;
    enum class ErrorWatch { None, DebugOutput, Polling };
    ErrorWatch m_errorWatch = ErrorWatch::None;
    std::uint64_t m_glErrors = 0;
    std::string m_lastGlError;
    std::uint32_t m_resetStatus = 0; // the first reset reported (GL_*_CONTEXT_RESET), or 0
};

} // namespace terrain
