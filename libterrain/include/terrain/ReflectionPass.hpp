#pragma once

#include <terrain/Camera.hpp>
#include <terrain/Extent.hpp>
#include <terrain/GlContext.hpp>
#include <terrain/Image.hpp>
#include <terrain/ReflectionDesc.hpp>
#include <terrain/RenderView.hpp>

#include <cstdint>
#include <functional>
#include <memory>

namespace terrain {

// Renders the scene from the camera mirrored in the water plane into its own colour + depth
// target, with a clip plane so nothing below the water is reflected. Its size is its own setting
// (ReflectionDesc), independent of the window; it restores the caller's framebuffer and viewport.
// The target is cleared to transparent black, so its alpha tells where something was reflected.
class ReflectionPass {
public:
    ReflectionPass(GlContext& context, const ReflectionDesc& desc);
    ~ReflectionPass();
    ReflectionPass(const ReflectionPass&) = delete;
    ReflectionPass& operator=(const ReflectionPass&) = delete;

    // The mirrored view of `camera` for water at `waterLevel`, with the clip plane set.
    RenderView mirroredView(const Camera& camera, float waterLevel, Extent windowSize) const;
    // Renders `drawScene` (called once with the mirrored view) into the target. Never throws.
    void render(const Camera& camera, float waterLevel, Extent windowSize,
                const std::function<void(const RenderView&)>& drawScene);

    // Target size for a given window size (resolutionScale or the fixed size).
    Extent targetSize(Extent windowSize) const;
    Extent size() const; // current target size (0x0 before the first render)
    const ReflectionDesc& desc() const;
    // The target's colour, top row first (tests, debugging): sRGB-encoded bytes of an sRGB8
    // target, linear light clamped to 0..1 of an HDR one (ReflectionDesc::hdr).
    Image readColour() const;
    // GL name of the mirrored view's colour (GL_TEXTURE_2D), for interop.
    std::uint32_t colourTextureName() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace terrain
