// Contexts and back-ends: a headless context, the back-end classes, a window when there is a
// display.

#include "ExampleCheck.hpp"

#include <terrain/Backend.hpp>
#include <terrain/ContextDesc.hpp>
#include <terrain/EglContext.hpp>
#include <terrain/Extent.hpp>
#include <terrain/GlContext.hpp>
#include <terrain/GlfwContext.hpp>
#include <terrain/HeadlessContext.hpp>
#include <terrain/Image.hpp>
#include <terrain/Key.hpp>
#include <terrain/OsMesaContext.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>

namespace {

bool compiled(terrain::Backend backend) {
    const auto all = terrain::compiledBackends();
    return std::find(all.begin(), all.end(), backend) != all.end();
}

void listBackends() {
    // [backends]
    for (terrain::Backend backend : terrain::compiledBackends()) {
        std::printf("compiled in: %s\n", terrain::toString(backend)); // "egl", "osmesa", "glfw"
    }
    const terrain::Backend chosen = terrain::parseBackend("osmesa"); // Error for other text
    // [backends]
    example::check(chosen == terrain::Backend::OsMesa, "parseBackend reads the name");
}

void eglContext() {
    // [egl-context]
    terrain::EglContext egl({.width = 32, .height = 32}); // EglPlatform::Auto
    std::printf("EGL opened %s\n",
                egl.platform() == terrain::EglPlatform::Device ? "a GPU device" : "surfaceless");
    // [egl-context]
    example::check(egl.framebufferSize() == terrain::Extent{32, 32}, "EGL target size");
}

void osMesaContext() {
    // [osmesa-context]
    terrain::OsMesaContext software({.width = 32, .height = 32}); // pure software rendering
    software.makeCurrent(); // GL calls on this thread now go to `software`
    // [osmesa-context]
    example::check(software.readPixels().width() == 32, "OSMesa target size");
}

// Opens a window; main runs it only when there is a display.
void windowContext() {
    // [glfw-context]
    terrain::GlfwContext window(
        {.width = 320, .height = 240, .title = "example", .visible = false});
    window.onKey = [&](terrain::Key key, terrain::KeyAction action) {
        if (key == terrain::Key::Escape && action == terrain::KeyAction::Press) {
            window.requestClose();
        }
    };
    window.onFramebufferResize = [](terrain::Extent size) {
        std::printf("framebuffer now %dx%d\n", size.width, size.height);
    };
    for (int frame = 0; frame < 3 && !window.shouldClose(); ++frame) {
        window.pollEvents();
        // scene.render(camera) goes here
        window.swapBuffers();
    }
    // [glfw-context]
}

} // namespace

int main() {
    listBackends();
    if (!example::headlessBackendAvailable()) {
        return example::kSkipped;
    }
    // [headless-context]
    // EGL when it works, else OSMesa (TERRAIN_GL_BACKEND=egl|osmesa forces one).
    std::unique_ptr<terrain::GlContext> context =
        terrain::createHeadlessContext({.width = 64, .height = 48});
    std::printf("%s: %s, %s\n", terrain::toString(context->backend()),
                context->rendererName().c_str(), context->versionString().c_str());
    const terrain::Extent size = context->framebufferSize(); // 64 x 48
    context->resize({32, 24});
    const terrain::Image frame = context->readPixels(); // RGBA8, top row first
    // [headless-context]
    example::check(size == terrain::Extent{64, 48}, "the requested size");
    example::check(frame.width() == 32 && frame.height() == 24 && frame.channels() == 4 &&
                       frame.pixelType() == terrain::PixelType::U8,
                   "readPixels follows resize and gives RGBA8");

    // Each back-end's own class, on the back-end this run tests.
    if (context->backend() == terrain::Backend::Egl) {
        eglContext();
    } else {
        osMesaContext();
    }
    context->makeCurrent();
    example::check(context->readPixels().width() == 32, "the first context works again");

    const char* display = std::getenv("DISPLAY");
    if (compiled(terrain::Backend::Glfw) && display != nullptr && *display != '\0') {
        windowContext();
    } else {
        std::printf("no display: the GlfwContext part did not run\n");
    }
    return 0;
}
