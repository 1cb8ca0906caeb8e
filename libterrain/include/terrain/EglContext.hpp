#pragma once

#include <terrain/ContextDesc.hpp>
#include <terrain/OffscreenContext.hpp>

#include <memory>
#include <string>
#include <vector>

namespace terrain {

// Which EGL platform to open. Auto prefers a hardware GPU device (EGL_EXT_device_enumeration, the
// usual path on the NVIDIA driver) and otherwise Mesa's surfaceless platform (llvmpipe or a Mesa
// GPU driver). The environment variable TERRAIN_EGL_PLATFORM=device|surfaceless overrides Auto.
enum class EglPlatform { Auto, Device, Surfaceless };

// Headless OpenGL 3.3 core through EGL, rendering into an off-screen default framebuffer.
class EglContext final : public OffscreenContext {
public:
    explicit EglContext(const ContextDesc& desc = {}, EglPlatform platform = EglPlatform::Auto);
    ~EglContext() override;

    Backend backend() const override { return Backend::Egl; }
    ProcAddress getProcAddress(const char* name) const override;
    // The platform actually opened (Device or Surfaceless).
    EglPlatform platform() const;
    // On the device platform, the index of the device opened (ContextDesc::eglDevice); -1 on the
    // surfaceless platform.
    int deviceIndex() const;
    // What rendered: "device 0 (/dev/dri/renderD128)", "device 1 (software)" or "surfaceless".
    std::string deviceDescription() const;

    // The EGL devices this machine offers, in eglQueryDevicesEXT's order, each described as
    // deviceDescription() would (empty when the EGL library cannot enumerate devices).
    static std::vector<std::string> devices();

private:
    void makeCurrentImpl() override;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace terrain
