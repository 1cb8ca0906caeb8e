#pragma once

// The one list of SceneDesc's keys: JSON reading, writing, --set overrides and the generated
// configuration reference (docs/configuration.md) all walk these functions, so a field added
// here is loadable, savable and documented at once. Field names are the C++ member names.
#include <terrain/SceneDesc.hpp>

namespace terrain::detail {

template <class V>
void describe(V& v, CameraDesc& d) {
    v.field("position", d.position, "eye position, world units");
    v.field("yaw", d.yaw, "degrees about +Y; 0 looks along +X, 90 along +Z");
    v.field("pitch", d.pitch, "degrees above the horizon");
    v.field("maxPitch", d.maxPitch, "limit of the pitch either way, degrees (< 90)");
    v.field("fov", d.fov, "vertical field of view, degrees");
    v.field("minFov", d.minFov, "scroll-zoom lower limit, degrees");
    v.field("maxFov", d.maxFov, "scroll-zoom upper limit, degrees");
    v.field("zoomStep", d.zoomStep, "fov change per scroll unit, degrees");
    v.field("mouseSensitivity", d.mouseSensitivity, "look rotation, degrees per pixel");
    v.field("maxSpeed", d.maxSpeed, "top flying speed, units/s");
    v.field("acceleration", d.acceleration, "speed gain while a key is held, units/s^2");
    v.field("deceleration", d.deceleration, "speed loss without input, units/s^2");
    v.field("nearPlane", d.nearPlane, "projection near distance, units");
    v.field("farPlane", d.farPlane, "projection far distance, units");
    v.field("collision", d.collision, "keep the eye above the terrain and the water");
    v.field("waterLevel", d.waterLevel, "water height for collision, units");
    v.field("collisionMargin", d.collisionMargin, "least eye height above terrain/water, units");
}

template <class V>
void describe(V& v, LightDesc& d) {
    v.field("position", d.position, "light position; the sun shines from here toward the origin");
    v.field("directional", d.directional, "true: a sun (directional); false: a point light");
    v.field("colour", d.colour, "linear RGB");
    v.field("intensity", d.intensity, "multiplies the colour");
    v.field("markerSize", d.markerSize, "edge of the light marker cube (M key), units");
}

template <class V>
void describe(V& v, SkyboxDesc& d) {
    v.field("faces", d.faces,
            "six face images +X, -X, +Y, -Y, +Z, -Z (the -Y may be \"\"); all \"\": no faces");
    v.field("panorama", d.panorama, "equirectangular sky image, used when no faces are given");
    v.field("scaleRatio", d.scaleRatio,
            "stretch of the sky cube (the reference's skyboxScaleRatio)");
    v.field("bakedFaceSize", d.bakedFaceSize,
            "face size when baking a panorama or the procedural sky, pixels");
    v.field("zenithColour", d.zenithColour, "procedural sky overhead, linear RGB");
    v.field("horizonColour", d.horizonColour, "procedural sky at the horizon, linear RGB");
    v.field("groundColour", d.groundColour, "procedural sky below the horizon, linear RGB");
    v.field("sunColour", d.sunColour, "procedural sun disc, linear RGB");
    v.field("sunAngularRadius", d.sunAngularRadius, "procedural sun radius, radians");
}

template <class V>
void describe(V& v, GerstnerWave& d) {
    v.field("direction", d.direction, "unit direction of travel (x, z)");
    v.field("wavelength", d.wavelength, "crest-to-crest distance, units (> 0)");
    v.field("amplitude", d.amplitude, "crest height, units (>= 0)");
    v.field("steepness", d.steepness, "Q in [0, 1]: horizontal motion relative to vertical");
    v.field("angularFrequency", d.angularFrequency, "w, rad/s (ignored when deepWater)");
    v.field("deepWater", d.deepWater, "use w = sqrt(g k) instead of angularFrequency");
    v.field("phase", d.phase, "phase offset, radians");
}

template <class V>
void describe(V& v, WaterDesc& d) {
    v.field("level", d.level, "rest height of the water plane, units (waterLevel)");
    v.field("horizontalScale", d.horizontalScale, "the grid spans [-1, 1]^2 times this");
    v.field("grid", d.grid, "quads per side (GRID)");
    v.field("speed", d.speed, "texture scroll, repeats per second (waterSpeed)");
    v.field("texture", d.texture, "colour texture; \"\": a procedural ripple texture");
    v.field("textureRepeat", d.textureRepeat, "texture repeats across the grid");
    v.objectArray("waves", d.waves.waves,
                  "Gerstner waves (at most 16); default: the reference's two waves, amplitude 0");
    v.field("ambient", d.ambient, "Phong ambient strength");
    v.field("diffuse", d.diffuse, "Phong diffuse strength");
    v.field("specular", d.specular, "Phong specular strength");
    v.field("shininess", d.shininess, "Phong shininess exponent");
    v.field("terrainReflectionStrength", d.terrainReflectionStrength,
            "weight of the planar terrain reflection");
    v.field("skyboxReflectionStrength", d.skyboxReflectionStrength,
            "share of sky reflected looking straight down");
    v.field("fresnel", d.fresnel, "Schlick Fresnel mix (false: the reference's fixed 50%)");
    v.field("fresnelF0", d.fresnelF0, "reflectance at normal incidence");
    v.field("reflectionDistortion", d.reflectionDistortion,
            "screen-space ripple of the reflection by the wave normal");
    v.field("tint", d.tint, "multiplies the water texture, linear RGB");
}

template <class V>
void describe(V& v, ReflectionDesc& d) {
    v.field("enabled", d.enabled, "render the planar terrain reflection");
    v.field("resolutionScale", d.resolutionScale, "target size as a fraction of the window");
    v.field("width", d.width, "fixed target width, pixels (0: use resolutionScale)");
    v.field("height", d.height, "fixed target height, pixels (0: use resolutionScale)");
    v.field("clipOffset", d.clipOffset,
            "how far below the water the clip plane lets geometry through, units");
}

template <class V>
void describe(V& v, SceneDesc& d) {
    v.object("camera", d.camera, "the fly camera");
    v.object("light", d.light, "the light");
    v.object("skybox", d.skybox, "the sky");
    v.object("water", d.water, "the water surface");
    v.object("reflection", d.reflection, "the planar reflection pass");
    v.field("clearColour", d.clearColour, "colour behind everything, linear RGB");
}

} // namespace terrain::detail
