#include "render/PassWarmUp.hpp"

#include <terrain/Camera.hpp>
#include <terrain/FrameInputs.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/Terrain.hpp>

#include "gl/Gl.hpp"
#include "render/GlStateGuard.hpp"

#include <vector>

namespace terrain::detail {

namespace {

// A terrain with a height texture like any field's and nothing else worth making.
Terrain standInTerrain(GlContext& context) {
    TerrainDesc d;
    d.layerMaps = false;
    d.layeredMaterial = false;
    d.fragmentNormalTexture = false;
    return Terrain(context, Heightfield::fromSamples(3, 3, std::vector<float>(9, 0.0f)), d);
}

} // namespace

void warmUpPassesWithoutTheTerrain(GlContext& context, const SceneDesc& desc, const Skybox& skybox,
                                   ReflectionPass& reflection, const ShadowPass& shadow,
                                   const Water& water, PostProcess& post) {
    const Extent size = context.framebufferSize();
    if (size.width <= 0 || size.height <= 0) {
        return;
    }
    GlStateGuard guard;
    const Terrain standIn = standInTerrain(context);
    const Camera camera(desc.cameraDesc());
    // The water draws with a reflection only once the reflection has a target.
    const bool reflecting = desc.reflection.enabled && desc.water.enabled;
    if (reflecting) {
        reflection.render(camera, desc.water.level, size, [](const RenderView&) {});
    }
    if (post.enabled()) {
        post.begin(size);
    } else {
        glBindFramebuffer(GL_FRAMEBUFFER, context.defaultFramebuffer());
        glViewport(0, 0, size.width, size.height);
    }
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);
    glEnable(GL_FRAMEBUFFER_SRGB);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);

    FrameInputs frame;
    frame.view.view = camera.viewMatrix();
    frame.view.projection = camera.projectionMatrix(float(size.width) / float(size.height));
    frame.view.eye = camera.position();
    frame.view.viewport = size;
    frame.light = desc.light;
    frame.sky = &skybox;
    frame.shadow = desc.shadow.enabled ? &shadow : nullptr;
    frame.reflection = reflecting ? &reflection : nullptr;
    frame.terrain = &standIn;
    if (desc.water.enabled) {
        FrameInputs w = frame;
        if (post.enabled() && water.desc().refraction) {
            post.copyScene();
            w.sceneColour = post.sceneColour();
            w.sceneDepth = post.sceneDepth();
        }
        water.draw(w);
    }
    skybox.draw(frame.view.view, frame.view.projection, frame.fog, 0.0);
    if (post.enabled()) {
        post.finish(context.defaultFramebuffer());
    }
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);
}

} // namespace terrain::detail
