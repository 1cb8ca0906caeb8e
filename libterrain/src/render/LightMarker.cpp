#include "render/LightMarker.hpp"

#include <terrain/Error.hpp>
#include <terrain/Log.hpp>

#include "gl/Texture.hpp"
#include "render/TextureUnits.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <string>

namespace terrain::detail {
namespace {

// Unit cube as 36 vertices of position, normal, uv (the mesh shader's layout).
std::vector<float> cube() {
    static constexpr float kNormals[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                             {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    std::vector<float> v;
    for (const auto& n : kNormals) {
        // Two axes spanning the face, chosen so the winding is counter-clockwise from outside.
        const glm::vec3 normal(n[0], n[1], n[2]);
        const glm::vec3 a = std::abs(normal.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        const glm::vec3 b = glm::cross(normal, a);
        const glm::vec3 corners[4] = {normal - a - b, normal + a - b, normal + a + b,
                                      normal - a + b};
        for (int i : {0, 1, 2, 0, 2, 3}) {
            const glm::vec3 p = corners[i] * 0.5f;
            v.insert(v.end(), {p.x, p.y, p.z, normal.x, normal.y, normal.z, 0.0f, 0.0f});
        }
    }
    return v;
}

} // namespace

LightMarker::LightMarker(const LightDesc& light)
    : m_light(light) {}

void LightMarker::makeGlObjects() {
    m_program.emplace();
    const std::vector<float> vertices = cube();
    m_vertices = gl::Buffer::create(GL_ARRAY_BUFFER, std::span<const float>(vertices));
    m_vao = gl::VertexArray::create();
    m_vao.floatAttribute(0, 3, 8 * sizeof(float), 0);
    m_vao.floatAttribute(1, 3, 8 * sizeof(float), 3 * sizeof(float));
    m_vao.floatAttribute(2, 2, 8 * sizeof(float), 6 * sizeof(float));
    Image white(1, 1, 4, PixelType::U8);
    for (auto& b : white.u8()) {
        b = 255;
    }
    m_white = gl::Texture::create2D(white, {.mipmaps = false});
}

void LightMarker::draw(const glm::mat4& viewProjection) {
    if (!m_program && !m_failed) {
        try {
            makeGlObjects();
        } catch (const Error& e) {
            m_failed = true;
            m_program.reset();
            log(LogLevel::Error, std::string("light marker: ") + e.what());
        }
    }
    if (m_failed) {
        return;
    }
    const MeshProgram& p = *m_program;
    p.program.use();
    p.model.set(glm::scale(glm::translate(glm::mat4(1.0f), m_light.position.value()),
                           glm::vec3(m_light.markerSize.value())));
    p.viewProjection.set(viewProjection);
    p.tint.set(glm::vec4(m_light.colour * m_light.intensity, 1.0f));
    p.lit.set(false); // the marker is the light: unlit
    p.texture.set(units::kColour);
    m_white.bind(units::kColour);
    m_vao.bind();
    glDrawArrays(GL_TRIANGLES, 0, 36);
}

} // namespace terrain::detail
