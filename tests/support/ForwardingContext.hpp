#pragma once

#include <terrain/GlContext.hpp>

namespace terrain::test {

// The real context seen through another GlContext: it draws into the real one's framebuffer and
// loads its entry points through getProcAddress, which a test overrides to stand in for a driver
// that lacks one, or that answers a query its own way. create() loads the table.
class ForwardingContext : public GlContext {
public:
    explicit ForwardingContext(GlContext& real)
        : m_real(real) {}
    ~ForwardingContext() override { releaseCurrentTable(); }
    void create() {
        makeCurrentImpl();
        finishCreation(false);
    }
    Backend backend() const override { return m_real.backend(); }
    ProcAddress getProcAddress(const char* name) const override {
        return m_real.getProcAddress(name);
    }
    Extent framebufferSize() const override { return m_real.framebufferSize(); }
    std::uint32_t defaultFramebuffer() const override { return m_real.defaultFramebuffer(); }
    void swapBuffers() override {}
    void resize(Extent) override {}

protected:
    void makeCurrentImpl() override { m_real.makeCurrent(); }

private:
    GlContext& m_real;
};

} // namespace terrain::test
