#include "render/MainPass.hpp"

#include "gl/Gl.hpp"

namespace terrain::detail {

RenderView mainViewOf(const Camera& camera, Extent size) {
    const float aspect = size.height > 0 ? float(size.width) / float(size.height) : 1.0f;
    RenderView view;
    view.view = camera.viewMatrix();
    view.projection = camera.projectionMatrix(aspect);
    view.eye = camera.position();
    view.viewport = size;
    return view;
}

void beginMainPass(GlContext& context, PostProcess& post, Extent size) {
    if (post.enabled()) {
        post.begin(size);
    } else {
        glBindFramebuffer(GL_FRAMEBUFFER, context.defaultFramebuffer());
        glViewport(0, 0, size.width, size.height);
    }
    glEnable(GL_FRAMEBUFFER_SRGB);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
}

void drawWater(const Water& water, PostProcess& post, FrameInputs frame) {
    if (post.enabled() && water.desc().refraction) {
        post.copyScene();
        frame.sceneColour = post.sceneColour();
        frame.sceneDepth = post.sceneDepth();
    }
    water.draw(frame);
}

GLuint drawWeather(const WeatherSystem& weather, PostProcess& post, FrameInputs frame) {
    if (!(post.enabled() && weather.desc().softParticles && weather.enabled())) {
        weather.draw(frame);
        return 0;
    }
    // The fog puffs read the frame's depth, so they draw into its colour alone (the rain into
    // the frame itself, depth-tested); the post pass blends their low-resolution layer over the
    // frame as it tone maps it.
    post.bindColourOnly();
    frame.sceneDepth = post.frameDepth();
    frame.sceneFramebuffer = post.frameFramebuffer();
    return weather.drawLeavingFogLayer(frame);
}

} // namespace terrain::detail
