#pragma once

#include <terrain/Fitted.hpp>
#include <terrain/FogDesc.hpp>
#include <terrain/FogState.hpp>
#include <terrain/RainDesc.hpp>

#include <filesystem>

namespace terrain {

// Rain, fog particles and distance fog, switched together (the viewer's N key).
struct WeatherDesc {
    bool enabled = false; // the reference starts with weather off
    RainDesc rain{};
    FogDesc fog{};
    // Distance fog on terrain, water and sky while the weather is on (reference: 20..60).
    FogState distanceFog{.enabled = true};
    // Billboard images (RGBA, any format Image reads); empty: procedural sprites.
    std::filesystem::path rainTexture{};
    std::filesystem::path fogTexture{};
    // Rain billboards are this much narrower than tall (a streak).
    float rainAspect = 0.12f;
    // Soft particles, in an HDR frame (post.hdr): each particle fades in over this distance in
    // front of whatever is behind it, instead of cutting a hard line into the terrain or the
    // water (island 0.1 units for rain, 1.5 for fog puffs; scaled with the terrain's extent).
    // Rain given the frame's framebuffer (FrameInputs::sceneFramebuffer, as a Scene gives it) is
    // depth-tested there instead and fades out over its last rainSoftDistance units of fall: a
    // drop is a pixel or two wide, where a soft edge does not show, but where it lands does.
    bool softParticles = true;
    Fitted<float> rainSoftDistance = Fitted<float>::follow(0.1f);
    Fitted<float> fogSoftDistance = Fitted<float>::follow(1.5f);
    // Soft fog puffs are drawn into a layer this many times smaller than the frame on each side
    // and blended over it (1: into the frame itself). Puffs are big, soft and faint, and their
    // fill is most of what weather costs; at 4 (the default) they cost a sixteenth of it. Only
    // soft particles use the layer (they test the frame's depth themselves); without them puffs
    // draw into the frame, depth-tested.
    int fogDownsample = 4;
    // Rain as thin streaks along its fall direction: at most rainStreakWidth pixels wide (a
    // thinner drop fades rather than shrinks) and rainStreakLength long, and drops nearer than
    // rainNearFade (island 1 unit, scaled) fade out. Off: the reference's upright billboards,
    // which near the camera become long bars.
    bool rainStreaks = true;
    float rainStreakWidth = 1.5f;
    float rainStreakLength = 48.0f;
    Fitted<float> rainNearFade = Fitted<float>::follow(1.0f);

    // Throws Error naming the field.
    void validate() const;
};

} // namespace terrain
