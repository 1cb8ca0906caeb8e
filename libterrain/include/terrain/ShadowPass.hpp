#pragma once

#include <terrain/GlContext.hpp>
#include <terrain/LightDesc.hpp>
#include <terrain/RenderView.hpp>
#include <terrain/ShadowDesc.hpp>

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <memory>

namespace terrain {

class Terrain;

// Depth-only pass of the terrain from the sun into its own depth texture, with an orthographic
// frustum fitted to the terrain's bounds. The casters are chosen by the map's texel size, not by
// the camera (Terrain::selectForDepth), so the map is re-rendered only when the light or the
// terrain changes; surfaces read it with slope-scaled bias and PCF. Restores the caller's
// framebuffer and viewport.
class ShadowPass {
public:
    ShadowPass(GlContext& context, const ShadowDesc& desc);
    ~ShadowPass();
    ShadowPass(const ShadowPass&) = delete;
    ShadowPass& operator=(const ShadowPass&) = delete;

    // Brings the map up to date for `light` and `terrain`; renders only when something changed.
    // Returns true when it rendered. Never throws.
    bool update(Terrain& terrain, const LightDesc& light);
    // Forces the next update to render.
    void invalidate();

    const RenderView& lightView() const; // the light's view and orthographic projection
    glm::mat4 lightViewProjection() const;
    std::uint64_t renderCount() const; // how often the map was rendered (for tests and stats)
    const ShadowDesc& desc() const;
    // GL name of the depth map (GL_TEXTURE_2D with depth comparison on), for interop.
    std::uint32_t depthTextureName() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace terrain
