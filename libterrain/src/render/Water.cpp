#include <terrain/Error.hpp>
#include <terrain/ReflectionPass.hpp>
#include <terrain/Terrain.hpp>
#include <terrain/Water.hpp>

#include "core/DescCheck.hpp"
#include "core/ProceduralTextures.hpp"
#include "gl/Buffer.hpp"
#include "gl/Program.hpp"
#include "gl/Texture.hpp"
#include "gl/VertexArray.hpp"
#include "render/GerstnerUniforms.hpp"
#include "render/SurfaceUniforms.hpp"

#include <cmath>
#include <vector>

namespace terrain {

void WaterDesc::validate() const {
    using namespace detail;
    checkFinite("water.level", level);
    checkPositive("water.horizontalScale", horizontalScale);
    checkRange("water.grid", grid, 1, 4096);
    checkFinite("water.speed", speed);
    checkPositive("water.textureRepeat", textureRepeat);
    checkRange("water.ambient", ambient, 0.0f, 1.0f);
    checkRange("water.diffuse", diffuse, 0.0f, 1.0f);
    checkRange("water.specular", specular, 0.0f, 1.0f);
    checkRange("water.terrainReflectionStrength", terrainReflectionStrength, 0.0f, 1.0f);
    checkRange("water.skyboxReflectionStrength", skyboxReflectionStrength, 0.0f, 1.0f);
    checkRange("water.fresnelF0", fresnelF0, 0.0f, 1.0f);
    checkRange("water.shininess", shininess, 1.0f, 4096.0f);
    checkNonNegative("water.depthFalloff", depthFalloff);
    checkNonNegative("water.clarity", clarity);
    checkNonNegative("water.shallowTint", shallowTint);
    checkRange("water.reflectionDistortion", reflectionDistortion, 0.0f, 1.0f);
    checkNonNegative("water.tint", tint);
    try {
        waves.validate();
    } catch (const Error& e) {
        throw Error(std::string("water.") + e.what());
    }
}

struct Water::Impl {
    WaterDesc desc;
    gl::Program program;
    gl::Buffer vertices;
    gl::Buffer indices;
    gl::VertexArray vao;
    gl::Texture texture;
    GLsizei indexCount = 0;

    void buildGrid(int grid);
};

namespace {

gl::Texture waterTexture(const WaterDesc& desc) {
    return gl::Texture::create2D(desc.texture.empty() ? detail::rippleTexture(128, 7)
                                                      : Image::load(desc.texture),
                                 {.srgb = true});
}

} // namespace

Water::Water(GlContext& context, const WaterDesc& desc)
    : m_impl(std::make_unique<Impl>()) {
    desc.validate();
    context.makeCurrent();
    Impl& s = *m_impl;
    s.desc = desc;
    s.texture = waterTexture(desc);
    s.texture.setLabel("water texture");
    s.program = gl::Program::fromFiles("water.vert", "water.frag");
    s.buildGrid(desc.grid);
}

void Water::Impl::buildGrid(int grid) {
    // The rest grid: (grid + 1)^2 vertices over [-1, 1]^2 (the shader scales it by
    // horizontalScale), two triangles per quad, wound counter-clockwise seen from above.
    const int n = grid + 1;
    std::vector<float> rest(std::size_t(n) * std::size_t(n) * 2);
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const std::size_t v = (std::size_t(j) * std::size_t(n) + std::size_t(i)) * 2;
            rest[v] = -1.0f + 2.0f * float(i) / float(grid);
            rest[v + 1] = -1.0f + 2.0f * float(j) / float(grid);
        }
    }
    std::vector<std::uint32_t> index;
    index.reserve(std::size_t(grid) * std::size_t(grid) * 6);
    for (int j = 0; j < grid; ++j) {
        for (int i = 0; i < grid; ++i) {
            const auto a = std::uint32_t(j * n + i);
            const auto b = a + 1;
            const auto c = a + std::uint32_t(n);
            const auto d = c + 1;
            index.insert(index.end(), {a, c, b, b, c, d});
        }
    }
    indexCount = GLsizei(index.size());
    vao = gl::VertexArray::create();
    vao.bind();
    vertices = gl::Buffer::create(GL_ARRAY_BUFFER, std::span<const float>(rest));
    vao.floatAttribute(0, 2, 2 * sizeof(float), 0);
    indices = gl::Buffer::create(GL_ELEMENT_ARRAY_BUFFER, std::span<const std::uint32_t>(index));
    glBindVertexArray(0);
}

void Water::setDesc(const WaterDesc& desc) {
    desc.validate();
    Impl& s = *m_impl;
    if (desc.texture != s.desc.texture) {
        s.texture = waterTexture(desc);
    }
    if (desc.grid != s.desc.grid) {
        s.buildGrid(desc.grid);
    }
    s.desc = desc;
}

Water::~Water() = default;

void Water::draw(const FrameInputs& frame) const {
    const Impl& s = *m_impl;
    const WaterDesc& d = s.desc;
    const gl::Program& p = s.program;
    p.use();
    detail::setSurfaceUniforms(p, frame);
    setGerstnerUniforms(p, d.waves, frame.time);
    p.set("uLevel", d.level);
    p.set("uExtent", 2.0f * d.horizontalScale);
    p.set("uTextureRepeat", d.textureRepeat);
    const float scroll = float(std::fmod(double(d.speed) * frame.time, 1.0));
    p.set("uScroll", glm::vec2(scroll, scroll));
    p.set("uTint", d.tint);
    p.set("uAmbient", d.ambient);
    p.set("uDiffuse", d.diffuse);
    p.set("uSpecular", d.specular);
    p.set("uShininess", d.shininess);
    p.set("uTerrainReflection", d.terrainReflectionStrength);
    p.set("uSkyReflection", d.skyboxReflectionStrength);
    p.set("uFresnel", d.fresnel ? 1 : 0);
    p.set("uFresnelF0", d.fresnelF0);
    p.set("uDistortion", d.reflectionDistortion);
    p.set("uTexture", 0);
    p.set("uSky", 1);
    p.set("uReflection", 2);
    s.texture.bind(0);
    if (frame.sky != nullptr) {
        frame.sky->cubeMap().bind(1);
    }
    const bool haveReflection = frame.reflection != nullptr && frame.reflection->size().width > 0;
    p.set("uHaveReflection", haveReflection ? 1 : 0);
    if (haveReflection) {
        frame.reflection->colourTexture().bind(2);
    }
    const bool depthEffects = d.depthEffects && frame.terrain != nullptr;
    p.set("uDepthEffects", depthEffects ? 1 : 0);
    p.set("uShallowTint", d.shallowTint);
    p.set("uDepthFalloff", d.depthFalloff);
    p.set("uClarity", d.clarity);
    if (depthEffects) {
        const Heightfield& field = frame.terrain->heightfield();
        p.set("uTerrainHeights", 4);
        p.set("uTerrainFieldMax", glm::vec2(float(field.width() - 1), float(field.height() - 1)));
        p.set("uTerrainOrigin", field.origin());
        p.set("uTerrainSpacing", field.spacing());
        frame.terrain->heightTexture().bind(4);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    glDisable(GL_CULL_FACE); // steep waves show their back faces
    s.vao.bind();
    glDrawElements(GL_TRIANGLES, s.indexCount, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    glDisable(GL_BLEND);
}

void Water::stepWaveAmplitude(int steps) {
    m_impl->desc.waves.stepAmplitude(steps);
}

void Water::setWaves(const GerstnerWaves& waves) {
    waves.validate();
    m_impl->desc.waves = waves;
}

const GerstnerWaves& Water::waves() const {
    return m_impl->desc.waves;
}

const WaterDesc& Water::desc() const {
    return m_impl->desc;
}

std::size_t Water::triangleCount() const {
    return std::size_t(m_impl->indexCount) / 3;
}

} // namespace terrain
