#pragma once

#include "gl/Buffer.hpp"
#include "gl/Texture.hpp"
#include "gl/VertexArray.hpp"
#include "render/Programs.hpp"

#include <terrain/LightDesc.hpp>

#include <glm/mat4x4.hpp>

#include <optional>

namespace terrain::detail {

// The small unlit cube drawn at the light's position (the viewer's M key). Its GL objects are
// made when it is first drawn: it starts hidden, and a cold start pays for every shader made.
class LightMarker {
public:
    explicit LightMarker(const LightDesc& light);
    // Never throws: objects that cannot be made are logged once and nothing is drawn.
    void draw(const glm::mat4& viewProjection);

private:
    void makeGlObjects();

    LightDesc m_light;
    std::optional<MeshProgram> m_program;
    gl::Buffer m_vertices;
    gl::VertexArray m_vao;
    gl::Texture m_white;
    bool m_failed = false;
};

} // namespace terrain::detail
