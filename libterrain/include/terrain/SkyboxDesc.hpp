#pragma once

#include <terrain/Fitted.hpp>
#include <terrain/SkyModel.hpp>

#include <glm/vec3.hpp>

#include <array>
#include <filesystem>

namespace terrain {

// Where the sky comes from, in order of precedence: six face images, an equirectangular
// panorama, or (the default, no files) a procedural sky whose sun disc sits at the light.
struct SkyboxDesc {
    // Cube faces in GL order +X, -X, +Y, -Y, +Z, -Z, any format Image reads; all the same size.
    // An empty -Y (bottom) path is allowed: the bottom is filled with the lowest row of the
    // side faces (water covers it in the reference). All empty: no face images.
    std::array<std::filesystem::path, 6> faces{};
    // Equirectangular panorama (HDR/EXR/PNG ...), used when no faces are given.
    std::filesystem::path panorama{};
    // Stretch of the sky cube's geometry (the reference's skyboxScaleRatio), so its sun is round.
    glm::vec3 scaleRatio{1.0f, 1.0f, 1.4f};
    // Edge length in pixels of each cube face baked from a panorama or the procedural sky.
    int bakedFaceSize = 256;

    // The procedural sky's model. Preetham (the default) is drawn from `turbidity` and the light's
    // direction; the gradient from the colours below.
    SkyModel model = SkyModel::Preetham;
    float turbidity = 2.0f; // Preetham's haziness: 2 very clear ... 10 hazy (in [1.7, 10])
    // Preetham's sky radiance (kcd/m^2) times this is the linear colour drawn: 0.03 puts a clear
    // sky's zenith near 0.15, beside a white surface in full sun at 1.
    float skyBrightness = 0.03f;
    float sunBrightness = 40.0f; // the Preetham sun disc's radiance at its centre, linear
    bool clouds = true;          // drifting procedural clouds (Preetham sky)
    float cloudCover = 0.45f;    // share of the sky the clouds hide, in [0, 1]
    float cloudSpeed = 0.01f;    // cloud layer drift, cloud-layer heights per second
    // Aerial perspective: terrain and water fade with distance toward the sky's colour at the
    // horizon behind them, so distant land meets the sky without a seam (Preetham sky).
    bool aerialPerspective = true;
    // Distance at which the haze hides 63% (1 - 1/e) of what is behind it (island 200; fitted).
    Fitted<float> hazeDistance = Fitted<float>::follow(200.0f);

    // Gradient sky, linear RGB.
    glm::vec3 zenithColour{0.12f, 0.32f, 0.70f};
    glm::vec3 horizonColour{0.62f, 0.76f, 0.92f};
    glm::vec3 groundColour{0.20f, 0.24f, 0.30f};
    glm::vec3 sunColour{1.0f, 0.95f, 0.85f};
    float sunAngularRadius =
        0.03f; // radians, both models (the real sun is 0.0047; larger reads better)

    // The reference engine's layout: SkyBox1 = +X, SkyBox3 = -X, SkyBox4 = +Y (and its -Y),
    // SkyBox0 = +Z, SkyBox2 = -Z, as BMP files in `folder`.
    static SkyboxDesc referenceFaces(const std::filesystem::path& folder);

    // Throws Error naming the field (e.g. "skybox.bakedFaceSize") when a value is out of range.
    void validate() const;
};

} // namespace terrain
