#pragma once

#include <terrain/FogState.hpp>
#include <terrain/GlContext.hpp>
#include <terrain/SkyboxDesc.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>

namespace terrain {

// The sky as a cube map, drawn last with its depth forced to the far plane (z = w, GL_LEQUAL)
// and the view's translation removed, so it always sits behind everything.
class Skybox {
public:
    // Loads faces or a panorama, or bakes the procedural sky with its sun toward `toSun`.
    // Throws Error naming the file or field. The context must be current.
    Skybox(GlContext& context, const SkyboxDesc& desc, glm::vec3 toSun);
    ~Skybox();
    Skybox(const Skybox&) = delete;
    Skybox& operator=(const Skybox&) = delete;

    // Moves the procedural sun (re-bakes the cube map; no-op for image skies).
    void setSunDirection(glm::vec3 toSun);
    // Draws into the bound framebuffer; `time` (seconds) drifts the Preetham sky's clouds.
    // Never throws.
    void draw(const glm::mat4& view, const glm::mat4& projection, const FogState& fog,
              double time = 0.0) const;

    bool isProcedural() const;
    const SkyboxDesc& desc() const;
    // The Preetham sky's light (LightDesc::skyLight): on a surface facing straight up and one
    // facing straight down (the ground's bounce), per linear RGB channel as a fraction of the
    // sun's illuminance square to it. Only the procedural Preetham sky has one (hasSkyLight);
    // the others return zero.
    bool hasSkyLight() const;
    glm::vec3 skyLightFromAbove() const;
    glm::vec3 skyLightFromBelow() const;
    // GL name of the sky's cube map (GL_TEXTURE_CUBE_MAP; reflections in water, interop).
    std::uint32_t cubeMapName() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace terrain
