#include "render/FrameBlock.hpp"

#include <terrain/Skybox.hpp>
#include <terrain/SkyboxDesc.hpp>

#include <glm/common.hpp>

#include <algorithm>
#include <array>
#include <cstddef>

namespace terrain::detail {

// A mirror that compiles to the GLSL layout: std140 puts a vec3 on 16 bytes and lets a float
// follow in its last four, which these members rely on.
static_assert(offsetof(FrameBlockData, fogStart) == 92);
static_assert(offsetof(FrameBlockData, viewport) == 168);
static_assert(offsetof(FrameBlockData, skyStretch) == 176);
static_assert(offsetof(FrameBlockData, ambientAbove) == 192);
static_assert(sizeof(FrameBlockData) == 224);

namespace {

// The materials' default ambient, the reference's 0.2, stands for the sky's light as it is: a
// material's ambient of 0.2 takes the sky's irradiance unscaled, 0.4 twice it.
constexpr float kAmbientForSkyLight = 0.2f;

} // namespace

FrameBlockData FrameBlockData::from(const FrameInputs& frame) {
    FrameBlockData b;
    b.viewProjection = frame.view.viewProjection();
    b.clipPlane = frame.view.clipEnabled ? frame.view.clipPlane : glm::vec4(0, 0, 0, 1);
    b.eye = frame.view.eye;
    b.toLight = frame.light.toLight();
    b.lightPosition =
        glm::vec4(frame.light.position.value(), frame.light.directional ? 0.0f : 1.0f);
    b.lightColour = frame.light.colour * frame.light.intensity;
    b.ambientAbove = b.ambientBelow = glm::vec4(b.lightColour, 0.0f);
    if (frame.light.skyLight && frame.sky != nullptr && frame.sky->hasSkyLight()) {
        b.ambientAbove =
            glm::vec4(b.lightColour * frame.sky->skyLightFromAbove(), 0.0f) / kAmbientForSkyLight;
        b.ambientBelow =
            glm::vec4(b.lightColour * frame.sky->skyLightFromBelow(), 0.0f) / kAmbientForSkyLight;
    }
    b.lit = frame.lighting ? 1 : 0;
    b.fogEnabled = frame.fog.enabled ? 1 : 0;
    b.fogColour = frame.fog.colour;
    b.fogStart = frame.fog.start;
    b.fogEnd = frame.fog.end;
    b.fogHeightDensity = frame.fog.heightDensity;
    b.fogHeightFalloff = frame.fog.heightFalloff;
    b.viewport = glm::vec2(float(std::max(1, frame.view.viewport.width)),
                           float(std::max(1, frame.view.viewport.height)));
    if (frame.sky != nullptr && frame.hazeDensity > 0.0f) {
        b.hazeDensity = frame.hazeDensity;
        b.skyStretch = frame.sky->desc().scaleRatio;
    }
    return b;
}

void FrameBlock::attach(const gl::Program& program) {
#define TERRAIN_MEMBER(glsl, field)                                                                \
    gl::BlockMember {                                                                              \
        glsl, offsetof(FrameBlockData, field)                                                      \
    }
    static const std::array kMembers = {
        TERRAIN_MEMBER("uViewProjection", viewProjection),
        TERRAIN_MEMBER("uClipPlane", clipPlane),
        TERRAIN_MEMBER("uEye", eye),
        TERRAIN_MEMBER("uFogStart", fogStart),
        TERRAIN_MEMBER("uToLight", toLight),
        TERRAIN_MEMBER("uFogEnd", fogEnd),
        TERRAIN_MEMBER("uLightPosition", lightPosition),
        TERRAIN_MEMBER("uLightColour", lightColour),
        TERRAIN_MEMBER("uFogHeightDensity", fogHeightDensity),
        TERRAIN_MEMBER("uFogColour", fogColour),
        TERRAIN_MEMBER("uFogHeightFalloff", fogHeightFalloff),
        TERRAIN_MEMBER("uLit", lit),
        TERRAIN_MEMBER("uFogEnabled", fogEnabled),
        TERRAIN_MEMBER("uViewport", viewport),
        TERRAIN_MEMBER("uSkyStretch", skyStretch),
        TERRAIN_MEMBER("uHazeDensity", hazeDensity),
        TERRAIN_MEMBER("uAmbientAbove", ambientAbove),
        TERRAIN_MEMBER("uAmbientBelow", ambientBelow),
    };
#undef TERRAIN_MEMBER
    program.bindUniformBlock("FrameBlock", kBinding, sizeof(FrameBlockData), kMembers);
}

void FrameBlock::use(const FrameInputs& frame) {
    const FrameBlockData data = FrameBlockData::from(frame);
    const bool first = !m_buffer;
    if (first || !(data == m_uploaded)) {
        if (first) {
            m_buffer = gl::Buffer::create();
        }
        m_buffer.upload(GL_UNIFORM_BUFFER, std::as_bytes(std::span<const FrameBlockData>(&data, 1)),
                        GL_DYNAMIC_DRAW);
        if (first) {
            m_buffer.setLabel("frame block"); // once it exists: bound at least once
        }
        m_uploaded = data;
    }
    glBindBufferBase(GL_UNIFORM_BUFFER, kBinding, m_buffer.id());
}

} // namespace terrain::detail
