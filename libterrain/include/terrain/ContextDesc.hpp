#pragma once

#include <string>

namespace terrain {

// How to create a GlContext. Zero-argument construction gives the defaults listed here.
struct ContextDesc {
    int width = 800;  // default framebuffer width in pixels (headless target or window)
    int height = 600; // default framebuffer height in pixels
    // Route KHR_debug messages to the library logger (on by default in debug builds).
#ifdef NDEBUG
    bool debug = false;
#else
    bool debug = true;
#endif
    // EGL only: which EGL device to render on, by its index in eglQueryDevicesEXT's list
    // (EglContext::devices() lists them); -1 chooses (a hardware device first, then Mesa's
    // surfaceless platform). The environment variable TERRAIN_EGL_DEVICE=N overrides it.
    int eglDevice = -1;
    // Window-only settings (GlfwContext).
    std::string title = "libterrain";
    bool vsync = true;
    bool visible = true;
    bool resizable = true;
};

} // namespace terrain
