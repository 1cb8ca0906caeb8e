#include "render/PassWarmUp.hpp"

#include <terrain/Camera.hpp>
#include <terrain/FrameInputs.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/Terrain.hpp>

#include "gl/Gl.hpp"
#include "render/GlStateGuard.hpp"
#include "render/LowResolutionLayer.hpp"
#include "render/MainPass.hpp"

#include <vector>

namespace terrain::detail {

namespace {

// Whether the first frame's post pass blends the fog puffs' low-resolution layer over the frame:
// the weather is on from the start, its puffs soft and drawn into a layer, and some alive already
// (fog.prewarm). As Scene::render decides, less the puffs in view, which prewarmed fog around the
// camera has.
bool fogLayerInTheFirstFrame(const SceneDesc& desc, const PostProcess& post) {
    const WeatherDesc& w = desc.weather;
    return post.enabled() && w.enabled && w.softParticles && w.fogDownsample > 1 && w.fog.prewarm &&
           w.fog.spawnRate > 0.0f && w.fog.maxAlive > 0;
}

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
    const RenderView view = mainViewOf(camera, size);
    beginMainPass(context, post, size);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);

    FrameInputs frame;
    frame.view = view;
    frame.light = desc.light;
    frame.sky = &skybox;
    frame.shadow = desc.shadow.enabled ? &shadow : nullptr;
    frame.reflection = reflecting ? &reflection : nullptr;
    frame.terrain = &standIn;
    if (desc.water.enabled) {
        drawWater(water, post, frame);
    }
    skybox.draw(view.view, view.projection, frame.fog, 0.0);
    if (post.enabled()) {
        // In the variant the first frame draws: with a layer of the weather's kind where it has
        // one (its format keys the variant too; the procedural puff is white, so its layer holds
        // coverage alone), not a second compile in the first frame (0.09 s of it, cold).
        LowResolutionLayer fogLayer(context);
        const bool layered =
            fogLayerInTheFirstFrame(desc, post) &&
            fogLayer.resize(size, desc.weather.fogDownsample, desc.weather.fogTexture.empty());
        if (layered) {
            fogLayer.bind(); // cleared: no texel is read before it is written
        }
        post.finish(context.defaultFramebuffer(), layered ? fogLayer.texture() : 0);
    }
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);
}

} // namespace terrain::detail
