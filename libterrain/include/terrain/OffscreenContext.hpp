#pragma once

#include <terrain/GlContext.hpp>

#include <memory>

namespace terrain {

// A context whose default framebuffer is an off-screen colour + depth target it owns: the
// headless back-ends (EglContext, OsMesaContext) share it. swapBuffers() flushes; resize()
// replaces the target.
class OffscreenContext : public GlContext {
public:
    ~OffscreenContext() override;
    Extent framebufferSize() const override;
    std::uint32_t defaultFramebuffer() const override;
    void swapBuffers() override;
    void resize(Extent size) override;

protected:
    OffscreenContext();
    // The back-end calls these with its context current: createTarget once finishCreation has
    // run, destroyTarget before it destroys the context (GL objects need their context).
    void createTarget(Extent size);
    void destroyTarget();

private:
    struct Target;
    std::unique_ptr<Target> m_target;
};

} // namespace terrain
