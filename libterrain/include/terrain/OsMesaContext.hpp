#pragma once

#include <terrain/ContextDesc.hpp>
#include <terrain/OffscreenContext.hpp>

#include <memory>

namespace terrain {

// Pure software OpenGL 3.3 core through OSMesa, rendering into an off-screen default framebuffer.
class OsMesaContext final : public OffscreenContext {
public:
    explicit OsMesaContext(const ContextDesc& desc = {});
    ~OsMesaContext() override;

    Backend backend() const override { return Backend::OsMesa; }
    ProcAddress getProcAddress(const char* name) const override;

private:
    void makeCurrentImpl() override;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace terrain
