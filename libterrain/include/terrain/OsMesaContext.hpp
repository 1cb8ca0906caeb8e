#pragma once

#include <terrain/ContextDesc.hpp>
#include <terrain/GlContext.hpp>

#include <memory>

namespace terrain {

// Pure software OpenGL 3.3 core through OSMesa, rendering into an off-screen default framebuffer.
class OsMesaContext final : public GlContext {
public:
    explicit OsMesaContext(const ContextDesc& desc = {});
    ~OsMesaContext() override;

    Backend backend() const override { return Backend::OsMesa; }
    ProcAddress getProcAddress(const char* name) const override;
    Extent framebufferSize() const override;
    std::uint32_t defaultFramebuffer() const override;
    void swapBuffers() override;
    void resize(Extent size) override;

private:
    void makeCurrentImpl() override;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace terrain
