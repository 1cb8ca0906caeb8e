#include <terrain/Error.hpp>
#include <terrain/ReflectionPass.hpp>
#include <terrain/Terrain.hpp>
#include <terrain/Water.hpp>

#include "core/GridMesh.hpp"
#include "core/ProceduralTextures.hpp"
#include "gl/Buffer.hpp"
#include "gl/Texture.hpp"
#include "gl/VertexArray.hpp"
#include "render/FrameBlock.hpp"
#include "render/ProgramVariants.hpp"
#include "render/Programs.hpp"
#include "render/TextureUnits.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace terrain {

struct Water::Impl {
    WaterDesc desc;
    detail::ProgramVariants<detail::WaterProgram> programs;
    detail::FrameBlock frameBlock;
    gl::Buffer vertices;
    gl::Buffer indices;
    gl::VertexArray vao;
    gl::Texture texture;
    gl::Texture ripples; // WaterDesc::detailNormals' normal map
    GLsizei indexCount = 0;

    void buildGrid(int grid);
};

namespace {

gl::Texture waterTexture(const WaterDesc& desc) {
    return gl::Texture::create2D(desc.texture.empty() ? detail::rippleTexture(128, 7)
                                                      : Image::load(desc.texture),
                                 {.srgb = true});
}

// Where a tile-sized scroll is after `seconds`: wrapped in double precision, so a long run keeps
// its texture coordinates small.
glm::vec2 scrolled(glm::vec2 velocity, double seconds) {
    return {float(std::fmod(double(velocity.x) * seconds, 1.0)),
            float(std::fmod(double(velocity.y) * seconds, 1.0))};
}

void setSurface(const detail::WaterSurfaceUniforms& u, const WaterDesc& d, const FrameInputs& frame,
                bool refraction, bool foam) {
    u.detailNormals.set(d.detailNormals);
    u.detailNormalMap.set(detail::units::kRipples);
    u.detailScale.set(d.detailScale);
    u.detailStrength.set(d.detailStrength);
    // The two copies drift in different directions, in tiles per second of each copy.
    const float tilesPerSecond = d.detailSpeed / d.detailScale;
    u.detailOffsetA.set(scrolled(glm::vec2(0.8f, 0.6f) * tilesPerSecond, frame.time));
    u.detailOffsetB.set(scrolled(glm::vec2(-0.5f, 1.1f) * tilesPerSecond, frame.time));
    u.refraction.set(refraction);
    u.sceneColour.set(detail::units::kSceneColour);
    u.sceneDepth.set(frame.view.projection);
    u.refractionDistortion.set(d.refractionDistortion);
    u.absorption.set(d.absorption);
    u.foam.set(foam);
    u.foamDepth.set(std::max(float(d.foamDepth), 1e-6f));
    u.foamCrest.set(d.foamCrest);
    u.microfacet.set(d.microfacet);
    u.roughness.set(d.roughness);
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
    // Filtered within the nearest mipmap level, as the terrain's layer maps: blending two levels
    // doubled the cost of each of its two taps a fragment on a software rasteriser, and the
    // ripples fade out with distance before a step between levels could show.
    s.ripples = gl::Texture::create2D(detail::waterNormalTexture(256, 11),
                                      {.minFilter = GL_LINEAR_MIPMAP_NEAREST});
    s.ripples.setLabel("water ripple normals");
    s.buildGrid(desc.grid);
}

void Water::Impl::buildGrid(int grid) {
    // The rest grid: (grid + 1)^2 vertices over [-1, 1]^2 (the shader scales it by
    // horizontalScale), two triangles per quad, wound counter-clockwise seen from above.
    const std::vector<float> rest = detail::gridPoints(grid, -1.0f, 2.0f);
    const std::vector<std::uint32_t> index = detail::gridTriangles<std::uint32_t>(grid);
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
    Impl& s = *m_impl;
    const WaterDesc& d = s.desc;
    const bool haveReflection = frame.reflection != nullptr && frame.reflection->size().width > 0;
    const bool depthEffects = d.depthEffects && frame.terrain != nullptr;
    const bool refraction = d.refraction && frame.sceneColour != 0 && frame.sceneDepth != 0;
    // Foam needs the depth: the refraction's or the depth effects'.
    const bool foam = d.foam && (refraction || depthEffects);
    const detail::WaterProgram& p =
        s.programs.get({{"uHaveReflection", haveReflection},
                        {"uDepthEffects", depthEffects},
                        {"uRefraction", refraction},
                        {"uFoam", foam},
                        {"uDetailNormals", d.detailNormals},
                        {"uMicrofacet", d.microfacet},
                        {"uFresnel", d.fresnel},
                        {"uShadowEnabled", frame.shadow != nullptr},
                        {"uShadowPcf", detail::ShadowUniforms::usesPcfKernel(frame.shadow)}});
    p.program.use();
    s.frameBlock.use(frame);
    p.shadow.set(frame.shadow);
    p.waves.set(d.waves, frame.time);
    p.level.set(d.level);
    p.extent.set(2.0f * d.horizontalScale);
    p.textureRepeat.set(d.textureRepeat);
    const float scroll = float(std::fmod(double(d.speed) * frame.time, 1.0));
    p.scroll.set(glm::vec2(scroll, scroll));
    p.tint.set(d.tint);
    p.material.set(d.ambient, d.diffuse, d.specular, d.shininess);
    p.terrainReflection.set(d.terrainReflectionStrength);
    p.skyReflection.set(d.skyboxReflectionStrength);
    p.fresnel.set(d.fresnel);
    p.fresnelF0.set(d.fresnelF0);
    p.distortion.set(d.reflectionDistortion);
    p.texture.set(detail::units::kColour);
    p.sky.set(detail::units::kSky);
    p.reflection.set(detail::units::kReflection);
    p.terrainHeights.set(detail::units::kHeights);
    s.texture.bind(detail::units::kColour);
    if (frame.sky != nullptr) {
        gl::bindTexture(GL_TEXTURE_CUBE_MAP, frame.sky->cubeMapName(), detail::units::kSky);
    }
    p.haveReflection.set(haveReflection);
    if (haveReflection) {
        gl::bindTexture(GL_TEXTURE_2D, frame.reflection->colourTextureName(),
                        detail::units::kReflection);
    }
    p.depthEffects.set(depthEffects);
    p.shallowTint.set(d.shallowTint);
    p.depthFalloff.set(d.depthFalloff);
    p.clarity.set(d.clarity);
    if (depthEffects) {
        const Heightfield& field = frame.terrain->heightfield();
        p.terrainFieldMax.set(glm::vec2(float(field.width() - 1), float(field.height() - 1)));
        p.terrainOrigin.set(field.origin());
        p.terrainSpacing.set(field.spacing());
        gl::bindTexture(GL_TEXTURE_2D, frame.terrain->heightTextureName(), detail::units::kHeights);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    setSurface(p.surface, d, frame, refraction, foam);
    if (refraction) {
        gl::bindTexture(GL_TEXTURE_2D, frame.sceneColour, detail::units::kSceneColour);
        gl::bindTexture(GL_TEXTURE_2D, frame.sceneDepth, detail::units::kSceneDepth);
        glDisable(GL_BLEND); // the water composes the scene behind it itself
    }
    s.ripples.bind(detail::units::kRipples);
    glDisable(GL_CULL_FACE); // steep waves show their back faces
    s.vao.bind();
    glDrawElements(GL_TRIANGLES, s.indexCount, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    glDisable(GL_BLEND);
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
