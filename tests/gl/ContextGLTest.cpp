#include "support/GlTest.hpp"

#include "gl/Gl.hpp"

#include <terrain/EglContext.hpp>
#include <terrain/Error.hpp>
#include <terrain/OsMesaContext.hpp>

#include <cstdlib>

namespace terrain::test {
namespace {

using ContextGLTest = GlTest;

// The real context with one entry point hidden, as a driver that lacks it would be.
class HidingContext final : public GlContext {
public:
    HidingContext(GlContext& real, std::string hidden)
        : m_real(real)
        , m_hidden(std::move(hidden)) {}
    void create() {
        makeCurrentImpl();
        finishCreation(false);
    }
    ~HidingContext() override { releaseCurrentTable(); }
    Backend backend() const override { return m_real.backend(); }
    ProcAddress getProcAddress(const char* name) const override {
        return name == m_hidden ? nullptr : m_real.getProcAddress(name);
    }
    Extent framebufferSize() const override { return m_real.framebufferSize(); }
    std::uint32_t defaultFramebuffer() const override { return m_real.defaultFramebuffer(); }
    void swapBuffers() override {}
    void resize(Extent) override {}

protected:
    void makeCurrentImpl() override { m_real.makeCurrent(); }

private:
    GlContext& m_real;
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
    HidingContext unused(*context, "glScissor");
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
