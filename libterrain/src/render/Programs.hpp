#pragma once

// The library's GLSL programs, one typed class each: every uniform a handle resolved once when
// the program links, the whole list checked against the shaders then (a missing, misspelt or
// mistyped uniform, or one no handle sets, is an Error naming the program), texture units by
// name (render/TextureUnits.hpp), and the per-view data in the shared FrameBlock.

#include "gl/Program.hpp"
#include "render/GerstnerUniforms.hpp"
#include "render/ShadowUniforms.hpp"

namespace terrain {
class Heightfield;
class LodQuadtree;
} // namespace terrain

namespace terrain::detail {

// The Phong material every lit program passes to lighting.glsl's phong().
class PhongUniforms {
public:
    PhongUniforms() = default;
    explicit PhongUniforms(const gl::Program& program);
    void set(float ambient, float diffuse, float specular, float shininess) const;

private:
    gl::Uniform<float> m_ambient;
    gl::Uniform<float> m_diffuse;
    gl::Uniform<float> m_specular;
    gl::Uniform<float> m_shininess;
};

// terrain_patch.glsl and terrain_holes.glsl: what both terrain programs read of the field.
class TerrainFieldUniforms {
public:
    TerrainFieldUniforms() = default;
    explicit TerrainFieldUniforms(const gl::Program& program);
    // The field's size and placement (the tree's: full resolution also when streamed), the LOD
    // grid's, and the samplers' units (the textures themselves are bound by the terrain);
    // streamedTileSize > 0 reads heights from the tile array. The program must be current.
    void set(const LodQuadtree& tree, const glm::vec3& lodEye, bool hasHoles,
             int streamedTileSize) const;

private:
    gl::Sampler m_heights;
    gl::Uniform<glm::vec2> m_fieldMax;
    gl::Uniform<glm::vec2> m_origin;
    gl::Uniform<glm::vec2> m_spacing;
    gl::Uniform<glm::vec3> m_lodEye;
    gl::Sampler m_lodHeights;
    gl::Uniform<float> m_lodSpacing;
    gl::Uniform<glm::vec2> m_lodLast;
    gl::Uniform<float> m_lodVerticalWeight;
    gl::Uniform<bool> m_hasHoles;
    gl::Sampler m_cellHoles;
    gl::Uniform<bool> m_streamed;
    gl::Sampler m_tiles;
    gl::Sampler m_tileHoles;
    gl::Uniform<float> m_tileSize;
};

// The frame's depth as a texture (water_surface.glsl, particle.frag): the sampler and what turns
// a depth value back into distance along the view axis.
class SceneDepthUniforms {
public:
    SceneDepthUniforms() = default;
    explicit SceneDepthUniforms(const gl::Program& program);
    // Points the sampler at units::kSceneDepth; `projection` is the view's (perspective).
    void set(const glm::mat4& projection) const;

private:
    gl::Sampler m_depth;
    gl::Uniform<glm::vec2> m_params;
};

// water_surface.glsl: the modern water's ripples, refraction, foam and glint.
struct WaterSurfaceUniforms {
    WaterSurfaceUniforms() = default;
    explicit WaterSurfaceUniforms(const gl::Program& program);
    gl::Uniform<bool> detailNormals;
    gl::Sampler detailNormalMap;
    gl::Uniform<float> detailScale;
    gl::Uniform<float> detailStrength;
    gl::Uniform<glm::vec2> detailOffsetA;
    gl::Uniform<glm::vec2> detailOffsetB;
    gl::Uniform<bool> refraction;
    gl::Sampler sceneColour;
    SceneDepthUniforms sceneDepth;
    gl::Uniform<float> refractionDistortion;
    gl::Uniform<glm::vec3> absorption;
    gl::Uniform<bool> foam;
    gl::Uniform<float> foamDepth;
    gl::Uniform<float> foamCrest;
    gl::Uniform<bool> microfacet;
    gl::Uniform<float> roughness;
};

// terrain.vert + terrain.frag: the lit terrain; `fixed` makes a variant (gl::FixedBool).
struct TerrainProgram {
    explicit TerrainProgram(const std::vector<gl::FixedBool>& fixed = {});
    gl::Program program;
    TerrainFieldUniforms field;
    ShadowUniforms shadow;
    gl::Uniform<bool> textured;
    gl::Sampler colour;
    gl::Sampler detail;
    gl::Uniform<float> detailLevel;
    gl::Uniform<float> coastHeight;
    gl::Uniform<float> snowHeight;
    PhongUniforms material;
    gl::Uniform<bool> specularHighlight; // material's specular > 0
    gl::Uniform<bool> debugLevels;
    gl::Sampler sky; // aerial perspective's colour
    gl::Uniform<bool> layered;
    gl::Uniform<bool> fragmentNormals;
    gl::Uniform<bool> differenceTexture;
    gl::Sampler heightDifferences;
    gl::Uniform<float> differenceScale;
    gl::Uniform<bool> splat;
    gl::Sampler splatMap;
    gl::Uniform<bool> layerMaps;
    gl::Sampler layerMap;
    gl::Uniform<float> layerMapScale;
};

// terrain_depth.vert + terrain_depth.frag: the terrain's depth for the shadow map; `fixed` makes
// a variant (gl::FixedBool).
struct TerrainDepthProgram {
    explicit TerrainDepthProgram(const std::vector<gl::FixedBool>& fixed = {});
    gl::Program program;
    TerrainFieldUniforms field;
    gl::Uniform<glm::mat4> viewProjection;
};

// water.vert + water.frag; `fixed` makes a variant (gl::FixedBool).
struct WaterProgram {
    explicit WaterProgram(const std::vector<gl::FixedBool>& fixed = {});
    gl::Program program;
    ShadowUniforms shadow;
    GerstnerUniforms waves;
    gl::Uniform<float> level;
    gl::Uniform<float> extent;
    gl::Uniform<float> textureRepeat;
    gl::Uniform<glm::vec2> scroll;
    gl::Uniform<glm::vec3> tint;
    PhongUniforms material;
    gl::Uniform<float> terrainReflection;
    gl::Uniform<float> skyReflection;
    gl::Uniform<bool> fresnel;
    gl::Uniform<float> fresnelF0;
    gl::Uniform<float> distortion;
    gl::Sampler texture;
    gl::Sampler sky;
    gl::Sampler reflection;
    gl::Uniform<bool> haveReflection;
    gl::Uniform<bool> depthEffects;
    gl::Uniform<glm::vec3> shallowTint;
    gl::Uniform<float> depthFalloff;
    gl::Uniform<float> clarity;
    gl::Sampler terrainHeights;
    gl::Uniform<glm::vec2> terrainFieldMax;
    gl::Uniform<glm::vec2> terrainOrigin;
    gl::Uniform<glm::vec2> terrainSpacing;
    WaterSurfaceUniforms surface;
};

// particle.vert + particle.frag: rain drops and fog puffs as billboards; `fixed` makes a variant
// (gl::FixedBool).
struct ParticleProgram {
    explicit ParticleProgram(const std::vector<gl::FixedBool>& fixed = {});
    gl::Program program;
    gl::Sampler sprite;
    gl::Uniform<glm::vec4> colour;
    gl::Uniform<float> sizeScale;
    gl::Uniform<float> minSize;
    gl::Uniform<float> maxSize;
    gl::Uniform<float> aspect;
    gl::Uniform<bool> worldSized;
    gl::Uniform<float> worldSize;
    gl::Uniform<float> pixelsPerUnit;
    gl::Uniform<bool> streaks;
    gl::Uniform<glm::vec3> streakDirection;
    gl::Uniform<float> streakWidth;
    gl::Uniform<float> streakLength;
    gl::Uniform<float> nearFade;
    gl::Uniform<bool> soft;
    gl::Uniform<float> softDistance;
    gl::Uniform<glm::vec2> sceneDepthTexel;
    gl::Uniform<bool> rainProfile;
    SceneDepthUniforms sceneDepth;
};

// fullscreen.vert + particle_composite.frag: a low-resolution particle layer over the frame.
struct ParticleCompositeProgram {
    ParticleCompositeProgram();
    gl::Program program;
    gl::Sampler layer;
    gl::Uniform<glm::vec4> layerTint;
};

// skybox.vert + skybox.frag: the sky cube around the eye, with the Preetham sky's sun disc and
// clouds over it. Variants by uSunDisc and uClouds: a sky without them (the gradient, faces and
// panoramas) compiles out the clouds' noise, which a software rasteriser otherwise runs for every
// sky pixel.
struct SkyDrawProgram {
    explicit SkyDrawProgram(const std::vector<gl::FixedBool>& fixed = {});
    gl::Program program;
    gl::Uniform<glm::mat4> viewRotation;
    gl::Uniform<glm::mat4> projection;
    gl::Uniform<glm::vec3> scaleRatio;
    gl::Sampler sky;
    gl::Uniform<bool> fogEnabled;
    gl::Uniform<glm::vec3> fogColour;
    gl::Uniform<float> fogSkyBlend;
    gl::Uniform<bool> sunDisc;
    gl::Uniform<glm::vec3> toSun;
    gl::Uniform<float> sunCos;
    gl::Uniform<glm::vec3> sunRadiance;
    gl::Uniform<bool> clouds;
    gl::Uniform<float> cloudCover;
    gl::Uniform<glm::vec2> cloudOffset;
    gl::Uniform<glm::vec3> cloudLight;
};

// fullscreen.vert + sky_procedural.frag: bakes the gradient sky and sun into the cube's faces.
struct SkyProceduralBakeProgram {
    SkyProceduralBakeProgram();
    gl::Program program;
    gl::Uniform<int> face;
    gl::Uniform<glm::vec3> toSun;
    gl::Uniform<glm::vec3> zenith;
    gl::Uniform<glm::vec3> horizon;
    gl::Uniform<glm::vec3> ground;
    gl::Uniform<glm::vec3> sunColour;
    gl::Uniform<float> sunCos;
};

// fullscreen.vert + sky_preetham.frag: bakes the Preetham sky into the cube's faces.
struct SkyPreethamBakeProgram {
    SkyPreethamBakeProgram();
    gl::Program program;
    gl::Uniform<int> face;
    gl::Uniform<glm::vec3> scaleRatio;
    gl::Uniform<glm::vec3> toSun;
    gl::Uniform<glm::vec3> perezA;
    gl::Uniform<glm::vec3> perezB;
    gl::Uniform<glm::vec3> perezC;
    gl::Uniform<glm::vec3> perezD;
    gl::Uniform<glm::vec3> perezE;
    gl::Uniform<glm::vec3> zenithScale;
    gl::Uniform<float> brightness;
    gl::Uniform<glm::vec3> ground;
    gl::Uniform<glm::vec3> whiteBalance;
};

// fullscreen.vert + sky_panorama.frag: bakes an equirectangular panorama into the cube's faces.
struct SkyPanoramaBakeProgram {
    SkyPanoramaBakeProgram();
    gl::Program program;
    gl::Uniform<int> face;
    gl::Sampler panorama;
};

// fullscreen.vert + post.frag: the HDR frame, exposed, tone mapped and FXAA'd, into the output;
// `fixed` makes a variant (gl::FixedBool).
struct PostProgram {
    explicit PostProgram(const std::vector<gl::FixedBool>& fixed = {});
    gl::Program program;
    gl::Sampler hdr;
    gl::Uniform<float> exposure;
    gl::Uniform<bool> aces;
    gl::Uniform<bool> fxaa;
    gl::Uniform<glm::vec2> texel;
    gl::Uniform<bool> layered;
    gl::Sampler layer;
    gl::Uniform<glm::vec4> layerTint;
};

// mesh.vert + mesh.frag: a textured, optionally Phong-lit mesh (the light marker, tests).
struct MeshProgram {
    MeshProgram();
    gl::Program program;
    gl::Uniform<glm::mat4> model;
    gl::Uniform<glm::mat4> viewProjection;
    gl::Sampler texture;
    gl::Uniform<glm::vec4> tint;
    gl::Uniform<bool> lit;
    gl::Uniform<glm::vec3> toLight;
    gl::Uniform<glm::vec3> lightColour;
    gl::Uniform<glm::vec3> eye;
    PhongUniforms material;
};

} // namespace terrain::detail
