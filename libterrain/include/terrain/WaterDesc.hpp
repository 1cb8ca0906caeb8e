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

    // Ripples: two scrolling copies of a procedural normal map bend the wave normal, so the
    // reflection, refraction, glint and foam move on a calm sea too. Off: the wave normal alone.
    bool detailNormals = true;
    // World units per tile of the larger copy (island 1.5; scaled with the terrain's extent).
    Fitted<float> detailScale = Fitted<float>::follow(1.5f);
    float detailStrength = 0.2f; // slope the ripples add (0: none, 2 at most)
    // How fast the ripples drift, world units per second (island 0.06; scaled likewise).
    Fitted<float> detailSpeed = Fitted<float>::follow(0.06f);
    // Refraction, when the frame is HDR (post.hdr; the scene's colour and depth are copied before
    // the water): the scene behind, bent by the surface's slope by refractionDistortion (screen
    // fractions), loses light along the view ray under water at absorption times clarity per
    // unit (red first, as water does), while the water's own lit colour scatters in by clarity.
    // Off, or without HDR: depthEffects' blend.
    bool refraction = true;
    float refractionDistortion = 0.03f;
    glm::vec3 absorption{1.0f, 0.42f, 0.28f};
    // Foam along shores shallower than foamDepth (island 0.1 units; scaled with the relief) and
    // on crests where the waves' horizontal Jacobian falls below foamCrest (1 is still water).
    // It needs the water's depth: refraction or depthEffects.
    bool foam = true;
    Fitted<float> foamDepth = Fitted<float>::follow(0.1f);
    float foamCrest = 0.55f;
    // Sun glint from a GGX microfacet lobe of this roughness (times specular) instead of the
    // Phong highlight: bright and tight, it sparkles on the ripples in the HDR frame.
    bool microfacet = true;
    float roughness = 0.12f;

    // Throws Error naming the field ("water.grid must be in 1..4096, got 0").
    void validate() const;
};

} // namespace terrain
