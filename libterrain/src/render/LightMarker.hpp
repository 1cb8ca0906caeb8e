#pragma once

#include "gl/Buffer.hpp"
#include "gl/Texture.hpp"
#include "gl/VertexArray.hpp"
#include "render/Programs.hpp"

#include <terrain/LightDesc.hpp>

#include <glm/mat4x4.hpp>

#include <optional>

namespace terrain::detail {

// The small unlit cube drawn at the light's position (the viewer's M key).
class LightMarker {
public:
    explicit LightMarker(const LightDesc& light);
    void draw(const glm::mat4& viewProjection) const;

private:
    LightDesc m_light;
    std::optional<MeshProgram> m_program;
    gl::Buffer m_vertices;
    gl::VertexArray m_vao;
    gl::Texture m_white;
};

} // namespace terrain::detail
