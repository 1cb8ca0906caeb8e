#include <terrain/Error.hpp>
#include <terrain/Skybox.hpp>

#include "core/PreethamSky.hpp"
#include "gl/Buffer.hpp"
#include "gl/Framebuffer.hpp"
#include "gl/Texture.hpp"
#include "gl/VertexArray.hpp"
#include "render/GlStateGuard.hpp"
#include "render/ProgramVariants.hpp"
#include "render/Programs.hpp"
#include "render/TextureUnits.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace terrain {

SkyboxDesc SkyboxDesc::referenceFaces(const std::filesystem::path& folder) {
    SkyboxDesc desc;
    desc.faces = {folder / "SkyBox1.bmp", folder / "SkyBox3.bmp", folder / "SkyBox4.bmp",
                  folder / "SkyBox4.bmp", folder / "SkyBox0.bmp", folder / "SkyBox2.bmp"};
    return desc;
}

namespace {

// A unit cube as 36 vertices (the sky is seen from inside; culling is off while drawing it).
std::array<float, 108> cubeVertices() {
    std::array<float, 108> v{};
    static constexpr int kFaces[6][4][3] = {
        {{1, -1, -1}, {1, -1, 1}, {1, 1, 1}, {1, 1, -1}},
        {{-1, -1, 1}, {-1, -1, -1}, {-1, 1, -1}, {-1, 1, 1}},
        {{-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}},
        {{-1, -1, 1}, {1, -1, 1}, {1, -1, -1}, {-1, -1, -1}},
        {{1, -1, 1}, {-1, -1, 1}, {-1, 1, 1}, {1, 1, 1}},
        {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}},
    };
    static constexpr int kCorners[6] = {0, 1, 2, 0, 2, 3};
    std::size_t n = 0;
    for (const auto& face : kFaces) {
        for (int corner : kCorners) {
            for (int axis = 0; axis < 3; ++axis) {
                v[n++] = float(face[corner][axis]);
            }
        }
    }
    return v;
}

// The bottom face when none is given: the mean colour of the side faces' lowest rows.
Image fillBottom(const std::array<Image, 6>& faces) {
    const Image& like = faces[0];
    std::array<double, 4> sum{};
    int samples = 0;
    for (int f : {0, 1, 4, 5}) {
        const Image& face = faces[std::size_t(f)];
        for (int x = 0; x < face.width(); ++x) {
            for (int c = 0; c < face.channels(); ++c) {
                sum[std::size_t(c)] += face.normalized(x, face.height() - 1, c);
            }
            ++samples;
        }
    }
    Image flat(like.width(), like.height(), like.channels(), PixelType::F32);
    auto p = flat.f32();
    for (std::size_t i = 0; i < p.size(); ++i) {
        p[i] = float(sum[i % std::size_t(like.channels())] / samples);
    }
    return flat.converted(like.pixelType());
}

} // namespace

struct Skybox::Impl {
    SkyboxDesc desc;
    bool procedural = false;
    bool preetham = false; // procedural, Preetham's model: sun disc and clouds drawn per pixel
    detail::PreethamSky model;
    // What the Preetham draw needs of the model, made with it at each bake: the disc's radiance
    // through the air, and a cloud's colour in full sun.
    glm::vec3 sunRadiance{0.0f};
    glm::vec3 cloudLight{0.0f};
    detail::SkyIrradiance irradiance; // the sky's light on the ground, made at each bake
    gl::Texture cube;
    gl::Texture panorama;
    detail::ProgramVariants<detail::SkyDrawProgram> drawPrograms;
    std::optional<detail::SkyProceduralBakeProgram> proceduralBake;
    std::optional<detail::SkyPreethamBakeProgram> preethamBake;
    std::optional<detail::SkyPanoramaBakeProgram> panoramaBake;
    gl::Buffer vertices;
    gl::VertexArray vao;
    gl::VertexArray emptyVao; // for the fullscreen triangle

    // The draw's program for this sky: the sun disc and clouds compiled in for Preetham's alone.
    const detail::SkyDrawProgram& drawProgram() {
        return drawPrograms.get({{"uSunDisc", preetham}, {"uClouds", preetham && desc.clouds}});
    }

    void bake(glm::vec3 toSun) {
        detail::GlStateGuard guard;
        const gl::Framebuffer framebuffer = gl::Framebuffer::create();
        glViewport(0, 0, desc.bakedFaceSize, desc.bakedFaceSize);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);
        glDisable(GL_FRAMEBUFFER_SRGB);
        const gl::Uniform<int>* faceUniform = nullptr;
        if (preetham) {
            model = detail::PreethamSky::make(toSun, desc.turbidity);
            // A ground of 0.2 albedo (grass and rock, a little sand) throws light back up.
            irradiance = detail::skyIrradiance(model, desc.turbidity, 0.2f);
            const glm::vec3 transmittance =
                detail::sunTransmittance(model.sunZenith, desc.turbidity);
            sunRadiance = desc.sunBrightness * transmittance;
            // The sun's colour through the air, plus the sky's light from above.
            const glm::vec3 sunTint =
                transmittance / std::max({transmittance.r, transmittance.g, transmittance.b});
            cloudLight =
                0.7f * sunTint + 0.5f * desc.skyBrightness * model.linearRgb({0.0f, 1.0f, 0.0f});
            const detail::SkyPreethamBakeProgram& p = *preethamBake;
            p.program.use();
            p.scaleRatio.set(desc.scaleRatio);
            p.toSun.set(model.toSun);
            p.perezA.set(model.a);
            p.perezB.set(model.b);
            p.perezC.set(model.c);
            p.perezD.set(model.d);
            p.perezE.set(model.e);
            p.zenithScale.set(model.zenithScale());
            p.brightness.set(desc.skyBrightness);
            p.whiteBalance.set(detail::kSkyWhiteBalance);
            p.ground.set(desc.groundColour / glm::max(desc.horizonColour, glm::vec3(1e-3f)));
            faceUniform = &p.face;
        } else if (procedural) {
            const detail::SkyProceduralBakeProgram& p = *proceduralBake;
            p.program.use();
            // The cube is drawn stretched by scaleRatio but sampled by its unstretched position,
            // so the sun is baked where the stretched cube shows it along toSun.
            p.toSun.set(glm::normalize(toSun / desc.scaleRatio));
            p.zenith.set(desc.zenithColour);
            p.horizon.set(desc.horizonColour);
            p.ground.set(desc.groundColour);
            p.sunColour.set(desc.sunColour);
            p.sunCos.set(std::cos(desc.sunAngularRadius));
            faceUniform = &p.face;
        } else {
            const detail::SkyPanoramaBakeProgram& p = *panoramaBake;
            p.program.use();
            p.panorama.set(detail::units::kColour);
            panorama.bind(detail::units::kColour);
            faceUniform = &p.face;
        }
        emptyVao.bind();
        for (int face = 0; face < 6; ++face) {
            framebuffer.bind();
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                   GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), cube.id(), 0);
            faceUniform->set(face);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
    }
};

Skybox::Skybox(GlContext& context, const SkyboxDesc& desc, glm::vec3 toSun)
    : m_impl(std::make_unique<Impl>()) {
    desc.validate();
    context.makeCurrent();
    Impl& s = *m_impl;
    s.desc = desc;
    const bool haveFaces = !desc.faces[0].empty();
    if (haveFaces) {
        std::array<Image, 6> faces;
        for (std::size_t i = 0; i < 6; ++i) {
            if (!desc.faces[i].empty()) {
                faces[i] = Image::load(desc.faces[i]);
            }
        }
        if (faces[3].empty()) {
            faces[3] = fillBottom(faces);
        }
        for (std::size_t i = 0; i < 6; ++i) {
            if (faces[i].width() != faces[0].width() || faces[i].height() != faces[0].height() ||
                faces[i].width() != faces[i].height()) {
                throw Error(ErrorCode::BadData,
                            "skybox face '" + desc.faces[i].string() +
                                "': " + std::to_string(faces[i].width()) + "x" +
                                std::to_string(faces[i].height()) + " does not match face '" +
                                desc.faces[0].string() + "' (" + std::to_string(faces[0].width()) +
                                "x" + std::to_string(faces[0].height()) +
                                "); all faces must be square and the same size");
            }
            if (faces[i].channels() != faces[0].channels() ||
                faces[i].pixelType() != faces[0].pixelType()) {
                faces[i] = faces[i].converted(faces[0].pixelType());
            }
        }
        s.cube = gl::Texture::createCube(
            {&faces[0], &faces[1], &faces[2], &faces[3], &faces[4], &faces[5]},
            faces[0].pixelType() == PixelType::U8);
    } else {
        s.cube = gl::Texture::createCubeStorage(desc.bakedFaceSize, GL_RGBA16F);
        s.procedural = desc.panorama.empty();
        if (!s.procedural) {
            s.panorama =
                gl::Texture::create2D(Image::load(desc.panorama),
                                      {.srgb = true, .mipmaps = false, .wrap = GL_CLAMP_TO_EDGE});
        }
        s.preetham = s.procedural && desc.model == SkyModel::Preetham;
        if (s.preetham) {
            s.preethamBake.emplace();
        } else if (s.procedural) {
            s.proceduralBake.emplace();
        } else {
            s.panoramaBake.emplace();
        }
        s.emptyVao = gl::VertexArray::create();
        s.bake(toSun);
    }
    s.drawProgram(); // made here, so a shader error is the constructor's
    const auto cube = cubeVertices();
    s.vertices =
        gl::Buffer::create(GL_ARRAY_BUFFER, std::span<const float>(cube.data(), cube.size()));
    s.vao = gl::VertexArray::create();
    s.vao.floatAttribute(0, 3, 3 * sizeof(float), 0);
}

Skybox::~Skybox() = default;

void Skybox::setSunDirection(glm::vec3 toSun) {
    if (m_impl->procedural) {
        m_impl->bake(toSun);
    }
}

void Skybox::draw(const glm::mat4& view, const glm::mat4& projection, const FogState& fog,
                  double time) const {
    Impl& s = *m_impl;
    GLint depthFunc = GL_LESS;
    glGetIntegerv(GL_DEPTH_FUNC, &depthFunc);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL); // the sky's depth is exactly 1.0: pass where nothing was drawn
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE);
    const detail::SkyDrawProgram& p = s.drawProgram();
    p.program.use();
    p.viewRotation.set(glm::mat4(glm::mat3(view)));
    p.projection.set(projection);
    p.scaleRatio.set(s.desc.scaleRatio);
    p.sky.set(detail::units::kSky);
    p.fogEnabled.set(fog.enabled);
    p.fogColour.set(fog.colour);
    p.fogSkyBlend.set(fog.skyBlend);
    p.sunDisc.set(s.preetham);
    p.clouds.set(s.preetham && s.desc.clouds);
    if (s.preetham) {
        p.toSun.set(s.model.toSun);
        p.sunCos.set(std::cos(s.desc.sunAngularRadius));
        p.sunRadiance.set(s.sunRadiance);
        p.cloudCover.set(s.desc.cloudCover);
        // The wind blows toward +x, a little toward +z; the phase wraps so float time stays
        // exact after hours.
        const double drift = std::fmod(double(s.desc.cloudSpeed) * time, 4096.0);
        p.cloudOffset.set(glm::vec2(float(drift), float(0.3 * drift)));
        p.cloudLight.set(s.cloudLight);
    }
    s.cube.bind(detail::units::kSky);
    s.vao.bind();
    glDrawArrays(GL_TRIANGLES, 0, 36);
    glDepthMask(GL_TRUE);
    glDepthFunc(GLenum(depthFunc));
}

bool Skybox::hasSkyLight() const {
    return m_impl->preetham;
}

glm::vec3 Skybox::skyLightFromAbove() const {
    return m_impl->preetham ? m_impl->irradiance.fromAbove : glm::vec3(0.0f);
}

glm::vec3 Skybox::skyLightFromBelow() const {
    return m_impl->preetham ? m_impl->irradiance.fromBelow : glm::vec3(0.0f);
}

bool Skybox::isProcedural() const {
    return m_impl->procedural;
}

const SkyboxDesc& Skybox::desc() const {
    return m_impl->desc;
}

std::uint32_t Skybox::cubeMapName() const {
    return m_impl->cube.id();
}

} // namespace terrain
