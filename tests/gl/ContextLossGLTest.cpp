// A context the driver resets (a GPU hang, a driver update): Scene::render says so with a clear
// error, every frame, and the process lives on. No driver here can be made to reset on purpose,
// so the test stands the real context behind a wrapper that answers the two robustness queries
// as a reset driver would; every other call goes to the real one.
#include "support/ForwardingContext.hpp"
#include "support/GlTest.hpp"

#include "gl/Gl.hpp"

#include <terrain/Error.hpp>
#include <terrain/Scene.hpp>

#include <string>

namespace terrain::test {
namespace {

using ContextLossGLTest = GlTest;

// What the wrapped driver reports: GL_NO_ERROR until the test resets it.
GLenum g_resetStatus = GL_NO_ERROR;
PFNGLGETINTEGERVPROC g_realGetIntegerv = nullptr;

GLenum APIENTRY reportedResetStatus() {
    return g_resetStatus;
}

// The context was made to be told of resets (what EGL_LOSE_CONTEXT_ON_RESET_EXT asks for).
void APIENTRY getIntegervOfAToldContext(GLenum name, GLint* value) {
    if (name == GL_RESET_NOTIFICATION_STRATEGY) {
        *value = GL_LOSE_CONTEXT_ON_RESET;
        return;
    }
    g_realGetIntegerv(name, value);
}

class ResettableContext final : public ForwardingContext {
public:
    explicit ResettableContext(GlContext& real)
        : ForwardingContext(real) {
        g_realGetIntegerv =
            reinterpret_cast<PFNGLGETINTEGERVPROC>(real.getProcAddress("glGetIntegerv"));
        create();
    }
    ProcAddress getProcAddress(const char* name) const override {
        const std::string n = name;
        if (n == "glGetGraphicsResetStatus" || n == "glGetGraphicsResetStatusARB") {
            return reinterpret_cast<ProcAddress>(&reportedResetStatus);
        }
        if (n == "glGetIntegerv") {
            return reinterpret_cast<ProcAddress>(&getIntegervOfAToldContext);
        }
        return ForwardingContext::getProcAddress(name);
    }
};

TEST_F(ContextLossGLTest, AResetContextIsAClearErrorEveryFrameAndTheProcessLivesOn) {
    g_resetStatus = GL_NO_ERROR;
    ResettableContext told(*context);
    ASSERT_TRUE(told.detectsContextLoss());
    SceneDesc desc;
    desc.terrain.island.width = 65;
    {
        Scene scene(told, desc);
        Camera camera;
        EXPECT_NO_THROW(scene.render(camera));
        EXPECT_FALSE(told.contextLost());

        g_resetStatus = GL_GUILTY_CONTEXT_RESET;
        try {
            scene.render(camera);
            ADD_FAILURE() << "a reset context rendered on";
        } catch (const Error& e) {
            EXPECT_EQ(e.code(), ErrorCode::ContextLost);
            const std::string message = e.what();
            EXPECT_NE(message.find("reset by the driver"), std::string::npos) << message;
            EXPECT_NE(message.find("this context caused it"), std::string::npos) << message;
            EXPECT_NE(message.find("make a new context"), std::string::npos) << message;
            EXPECT_NE(message.find(toString(context->backend())), std::string::npos) << message;
        }
        // Drivers report a reset once; the context stays lost.
        g_resetStatus = GL_NO_ERROR;
        EXPECT_TRUE(told.contextLost());
        EXPECT_THROW(scene.render(camera), Error);
    } // the Scene goes without a crash
    // A context that was never told of resets reports none.
    context->makeCurrent();
    EXPECT_FALSE(context->contextLost());
    RecordProperty("detectsContextLoss", context->detectsContextLoss() ? "yes" : "no");
}

} // namespace
} // namespace terrain::test
