#pragma once

#include "gl/Buffer.hpp"
#include "gl/Program.hpp"

#include <terrain/FrameInputs.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>

namespace terrain::detail {

// The C++ mirror of shaders/frame_block.glsl's std140 block, member for member; FrameBlock::attach
// checks the driver's offsets against it when a program links.
struct FrameBlockData {
    glm::mat4 viewProjection{1.0f};
    glm::vec4 clipPlane{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec3 eye{0.0f};
    float fogStart = 0.0f;
    glm::vec3 toLight{0.0f, 1.0f, 0.0f};
    float fogEnd = 1.0f;
    glm::vec4 lightPosition{0.0f};
    glm::vec3 lightColour{1.0f};
    float fogHeightDensity = 0.0f;
    glm::vec3 fogColour{0.0f};
    float fogHeightFalloff = 0.0f;
    std::uint32_t lit = 1; // GLSL bool: four bytes, 0 or 1
    std::uint32_t fogEnabled = 0;
    glm::vec2 viewport{1.0f};
    glm::vec3 skyStretch{1.0f};   // the sky cube's scaleRatio: sample direction = world / it
    float hazeDensity = 0.0f;     // aerial perspective, per world unit (0: none)
    glm::vec4 ambientAbove{1.0f}; // rgb: ambient light facing up, per unit of material ambient
    glm::vec4 ambientBelow{1.0f}; // rgb: facing down

    static FrameBlockData from(const FrameInputs& frame);
    bool operator==(const FrameBlockData&) const = default;
};

// The per-view uniform buffer of one component. use() uploads a frame's block only when it
// differs from the last one uploaded (so a component drawn in the reflection and then the main
// view uploads twice a frame, and a still view never), and binds it for the next draws.
class FrameBlock {
public:
    static constexpr GLuint kBinding = 0;
    // Checks that `program`'s FrameBlock has this mirror's layout and binds it to kBinding.
    static void attach(const gl::Program& program);

    void use(const FrameInputs& frame);

private:
    gl::Buffer m_buffer;
    FrameBlockData m_uploaded{}; // what the buffer holds, once it exists
};

} // namespace terrain::detail
