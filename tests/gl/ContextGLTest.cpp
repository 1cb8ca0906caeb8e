#include "support/ForwardingContext.hpp"
#include "support/GlTest.hpp"

#include "gl/Gl.hpp"

#include <terrain/EglContext.hpp>
#include <terrain/Error.hpp>
#include <terrain/OsMesaContext.hpp>

#include <cstdlib>
#include <string>
#include <vector>

namespace terrain::test {
namespace {

using ContextGLTest = GlTest;

// The real context with one entry point hidden, as a driver that lacks it would be.
class HidingContext final : public ForwardingContext {
public:
    HidingContext(GlContext& real, std::string hidden)
        : ForwardingContext(real)
        , m_hidden(std::move(hidden)) {}
    ProcAddress getProcAddress(const char* name) const override {
        return name == m_hidden ? nullptr : ForwardingContext::getProcAddress(name);
    }

private:
    std::string m_hidden;
};

TEST_F(ContextGLTest, ADriverLackingARequiredEntryPointIsRefusedByName) {
    HidingContext lacking(*context, "glGenBuffers");
    try {
        lacking.create();
        ADD_FAILURE() << "a driver without glGenBuffers was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("glGenBuffers"), std::string::npos) << e.what();
    }
    // An entry point the library never calls is optional: its absence is no reason to refuse.
    HidingContext unused(*context, "glColorMask");
    EXPECT_NO_THROW(unused.create());
    context->makeCurrent();
    EXPECT_GE(gl::functionsOf(*context).majorVersion * 10 + gl::functionsOf(*context).minorVersion,
              33);
    EXPECT_FALSE(context->rendererName().empty());
}

// What makes every GL test fail on a GL error (GlTest::TearDown): the error is counted and named,
// through KHR_debug or, with TERRAIN_GL_POLL_ERRORS=1 (the gl-errors-polled tests), glGetError.
// On a context of its own, so the fixture's stays clean.
TEST_F(ContextGLTest, AGlErrorIsCountedAndNamed) {
    auto other = makeContext(8, 8);
    other->makeCurrent();
    EXPECT_EQ(other->glErrorCount(), 0u);
    glEnable(0x1234); // not a capability: GL_INVALID_ENUM
    other->checkGlErrors("a bad glEnable");
    EXPECT_EQ(other->glErrorCount(), 1u);
    EXPECT_NE(other->lastGlError().find("INVALID_ENUM"), std::string::npos) << other->lastGlError();
    other->checkGlErrors("nothing more");
    EXPECT_EQ(other->glErrorCount(), 1u) << "one error counts once";
    context->makeCurrent();
}

TEST_F(ContextGLTest, ClearAndReadBackTheDefaultFramebuffer) {
    EXPECT_EQ(context->framebufferSize(), (Extent{width, height}));
    glBindFramebuffer(GL_FRAMEBUFFER, context->defaultFramebuffer());
    glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const Image frame = context->readPixels();
    ASSERT_EQ(frame.width(), width);
    ASSERT_EQ(frame.height(), height);
    const auto p = frame.u8();
    EXPECT_EQ(p[0], 255);
    EXPECT_NEAR(p[1], 128, 1);
    EXPECT_EQ(p[2], 0);
    EXPECT_EQ(p[3], 255);
}

TEST_F(ContextGLTest, ReadPixelsIsTopRowFirst) {
    glBindFramebuffer(GL_FRAMEBUFFER, context->defaultFramebuffer());
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, height - 10, width, 10); // GL's top rows
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    const Image frame = context->readPixels();
    EXPECT_EQ(frame.u8()[1], 255) << "first row of the image must be the top of the frame";
    EXPECT_EQ(frame.u8()[std::size_t(width * (height - 1)) * 4 + 1], 0);
}

TEST_F(ContextGLTest, ResizeChangesTheDefaultFramebuffer) {
    context->resize({40, 30});
    EXPECT_EQ(context->framebufferSize(), (Extent{40, 30}));
    const Image frame = context->readPixels();
    EXPECT_EQ(frame.width(), 40);
    EXPECT_EQ(frame.height(), 30);
    EXPECT_THROW(context->resize({0, 30}), Error);
}

TEST_F(ContextGLTest, TwoContextsKeepTheirOwnState) {
    auto second = makeContext(16, 16);
    second->makeCurrent();
    glBindFramebuffer(GL_FRAMEBUFFER, second->defaultFramebuffer());
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    context->makeCurrent();
    glBindFramebuffer(GL_FRAMEBUFFER, context->defaultFramebuffer());
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_EQ(second->readPixels().u8()[2], 255);
    EXPECT_EQ(context->readPixels().u8()[0], 255);
    EXPECT_EQ(context->readPixels().u8()[2], 0);
}

TEST_F(ContextGLTest, InvalidSizeIsAnError) {
    EXPECT_THROW(makeContext(0, 10), Error);
    EXPECT_THROW(makeContext(10, -1), Error);
}

TEST(HeadlessContextTest, ForcedUnknownBackendIsAnErrorNamingIt) {
    const char* previous = std::getenv("TERRAIN_GL_BACKEND");
    const std::string saved = previous != nullptr ? previous : "";
    ::setenv("TERRAIN_GL_BACKEND", "vulkan", 1);
    try {
        createHeadlessContext();
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("vulkan"), std::string::npos) << e.what();
    }
    if (saved.empty()) {
        ::unsetenv("TERRAIN_GL_BACKEND");
    } else {
        ::setenv("TERRAIN_GL_BACKEND", saved.c_str(), 1);
    }
}

// Sets an environment variable for one scope, restoring what was there.
class ScopedEnvironment {
public:
    ScopedEnvironment(const char* name, const char* value)
        : m_name(name) {
        const char* previous = std::getenv(name);
        m_had = previous != nullptr;
        m_saved = m_had ? previous : "";
        ::setenv(name, value, 1);
    }
    ~ScopedEnvironment() {
        if (m_had) {
            ::setenv(m_name, m_saved.c_str(), 1);
        } else {
            ::unsetenv(m_name);
        }
    }
    ScopedEnvironment(const ScopedEnvironment&) = delete;
    ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

private:
    const char* m_name;
    bool m_had = false;
    std::string m_saved;
};

// ContextDesc::eglDevice renders on the device it names and says which; Mesa offers its software
// device on the device platform, so this machine has at least one.
TEST(EglDeviceTest, ADeviceChosenByIndexRendersAndSaysWhich) {
    const std::vector<std::string> devices = EglContext::devices();
    ASSERT_FALSE(devices.empty()) << "Mesa's EGL lists its software device";
    EglContext context(ContextDesc{.width = 8, .height = 8, .eglDevice = 0});
    EXPECT_EQ(context.platform(), EglPlatform::Device);
    EXPECT_EQ(context.deviceIndex(), 0);
    EXPECT_EQ(context.deviceDescription(), devices[0]);
    EXPECT_EQ(devices[0].rfind("device 0 (", 0), 0u) << devices[0];
    glBindFramebuffer(GL_FRAMEBUFFER, context.defaultFramebuffer());
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_EQ(context.readPixels().u8()[1], 255);
    // Chosen automatically, the context says where it landed too.
    const EglContext automatic(ContextDesc{.width = 8, .height = 8});
    EXPECT_FALSE(automatic.deviceDescription().empty());
    EXPECT_EQ(automatic.deviceIndex() >= 0, automatic.platform() == EglPlatform::Device);
}

// A device that is not there is an error naming how many there are, never a quiet fall-back to
// another device or back-end.
TEST(EglDeviceTest, AMissingDeviceIsAnErrorNotAFallBack) {
    const int count = int(EglContext::devices().size());
    const ContextDesc desc{.width = 8, .height = 8, .eglDevice = count};
    try {
        const EglContext context(desc);
        ADD_FAILURE() << "device " << count << " does not exist";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::InvalidValue);
        EXPECT_NE(std::string(e.what()).find("has " + std::to_string(count)), std::string::npos)
            << e.what();
    }
    const char* backend = std::getenv("TERRAIN_GL_BACKEND");
    if (backend == nullptr || std::string(backend) != "osmesa") {
        EXPECT_THROW(createHeadlessContext(desc), Error) << "no fall-back to OSMesa";
    }
    const ScopedEnvironment environment("TERRAIN_EGL_DEVICE", "first");
    try {
        const EglContext context(ContextDesc{.width = 8, .height = 8});
        ADD_FAILURE() << "TERRAIN_EGL_DEVICE=first is not an index";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::InvalidValue);
        EXPECT_NE(std::string(e.what()).find("TERRAIN_EGL_DEVICE='first'"), std::string::npos)
            << e.what();
    }
}

TEST(EglDeviceTest, TheEnvironmentOverridesTheDesc) {
    const ScopedEnvironment environment("TERRAIN_EGL_DEVICE", "0");
    const EglContext context(ContextDesc{.width = 8, .height = 8, .eglDevice = -1});
    EXPECT_EQ(context.deviceIndex(), 0);
    EXPECT_EQ(context.platform(), EglPlatform::Device);
}

TEST(HeadlessContextTest, EglAndOsMesaLiveInOneProcess) {
    std::unique_ptr<GlContext> egl;
    std::unique_ptr<GlContext> osmesa;
    try {
        egl = std::make_unique<EglContext>(ContextDesc{.width = 8, .height = 8});
        osmesa = std::make_unique<OsMesaContext>(ContextDesc{.width = 8, .height = 8});
    } catch (const Error& e) {
        GTEST_SKIP() << "needs both back-ends: " << e.what();
    }
    for (GlContext* c : {egl.get(), osmesa.get()}) {
        c->makeCurrent();
        glBindFramebuffer(GL_FRAMEBUFFER, c->defaultFramebuffer());
        glClearColor(c == egl.get() ? 1.0f : 0.0f, 1.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    EXPECT_EQ(egl->readPixels().u8()[0], 255);
    EXPECT_EQ(osmesa->readPixels().u8()[0], 0);
    EXPECT_EQ(osmesa->readPixels().u8()[1], 255);
}

} // namespace
} // namespace terrain::test
