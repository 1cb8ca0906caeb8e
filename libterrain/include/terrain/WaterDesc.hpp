#pragma once

#include <terrain/Fitted.hpp>
#include <terrain/GerstnerWaves.hpp>

#include <glm/vec3.hpp>

#include <filesystem>

namespace terrain {

// The water surface: a grid in the plane y = level, displaced by Gerstner waves on the GPU,
// textured, lit and reflecting the sky and the terrain. Defaults are the reference engine's.
// Fitted fields follow the terrain (Fitted.hpp; the island's values given).
struct WaterDesc {
    // Draw the water (default true); false leaves the terrain dry, with no reflection pass.
    bool enabled = true;
    // Rest height of the water plane, world units (island -1, the reference's waterLevel; sea
    // level 0 for a georeferenced terrain).
    Fitted<float> level = Fitted<float>::follow(-1.0f);
    // The grid spans [-1, 1]^2 times this around the terrain's centre (island 200, the
    // reference's waterHorizontalScale; scaled with the terrain's extent).
    Fitted<float> horizontalScale = Fitted<float>::follow(200.0f);
    int grid = 100;     // quads per side (GRID); worldStep = 2 * scale / grid
    float speed = 0.1f; // texture scroll, texture repeats per second (waterSpeed)
    // Colour texture, tiled with GL_REPEAT; empty: a procedural ripple texture.
    std::filesystem::path texture{};
    float textureRepeat = 100.0f; // texture repeats across the whole grid (default 100)
    GerstnerWaves waves = GerstnerWaves::referencePreset(0.0f); // the reference's wave, flat

    // Phong strengths (the reference's water).
    float ambient = 0.2f;
    float diffuse = 0.9f;
    float specular = 0.5f;
    float shininess = 64.0f;
    // Reflection: the planar terrain reflection covers the sky reflection by this weight where
    // terrain is reflected; the sky strength is the share reflected looking straight down.
    float terrainReflectionStrength = 0.9f;
    float skyboxReflectionStrength = 0.3f;
    // Schlick Fresnel: the reflected share rises from skyboxReflectionStrength looking straight
    // down to 1 at grazing angles, by Schlick's term with fresnelF0. Off: a fixed 50% mix, as
    // the reference.
    bool fresnel = true;
    float fresnelF0 = 0.02f; // reflectance at normal incidence (water: about 0.02)
    // Screen-space distortion of the planar reflection by the wave normal (0 = mirror-flat).
    float reflectionDistortion = 0.02f;
    glm::vec3 tint{0.55f, 0.75f, 0.85f}; // multiplies the texture colour (linear RGB)
    // Depth tint and refraction, from the terrain's heights under each water fragment: shallow
    // water takes shallowTint and lets the terrain below show through (the terrain is drawn
    // first; the water is blended over it, undistorted), deep water takes the plain tint and is
    // opaque. Off: the reference's uniform, opaque water.
    bool depthEffects = true;
    glm::vec3 shallowTint{0.6f, 0.85f, 0.8f}; // tint where the water is shallow (linear RGB)
    // Per world unit of depth: how fast the tint turns deep (island 3; divided by the terrain's
    // relief above the water relative to the island's).
    Fitted<float> depthFalloff = Fitted<float>::follow(3.0f);
    // Per world unit of depth: how fast the water turns opaque (island 3, fitted likewise).
    Fitted<float> clarity = Fitted<float>::follow(3.0f);

    // Throws Error naming the field ("water.grid must be in 1..4096, got 0").
    void validate() const;
};

} // namespace terrain
