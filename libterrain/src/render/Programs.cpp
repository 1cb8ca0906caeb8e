#include "render/Programs.hpp"

#include "render/FrameBlock.hpp"
#include "render/TextureUnits.hpp"

#include <terrain/Heightfield.hpp>
#include <terrain/LodQuadtree.hpp>

namespace terrain::detail {
namespace {

// The checks every program class ends with, once all its handles exist.
void checkComplete(const gl::Program& program, bool hasFrameBlock) {
    if (hasFrameBlock) {
        FrameBlock::attach(program);
    }
    program.requireEveryUniformResolved();
}

} // namespace

PhongUniforms::PhongUniforms(const gl::Program& p)
    : m_ambient(p["uAmbient"])
    , m_diffuse(p["uDiffuse"])
    , m_specular(p["uSpecular"])
    , m_shininess(p["uShininess"]) {}

void PhongUniforms::set(float ambient, float diffuse, float specular, float shininess) const {
    m_ambient.set(ambient);
    m_diffuse.set(diffuse);
    m_specular.set(specular);
    m_shininess.set(shininess);
}

TerrainFieldUniforms::TerrainFieldUniforms(const gl::Program& p)
    : m_heights(p["uHeights"])
    , m_fieldMax(p["uFieldMax"])
    , m_origin(p["uOrigin"])
    , m_spacing(p["uSpacing"])
    , m_lodEye(p["uLodEye"])
    , m_lodHeights(p["uLodHeights"])
    , m_lodSpacing(p["uLodSpacing"])
    , m_lodLast(p["uLodLast"])
    , m_lodVerticalWeight(p["uLodVerticalWeight"])
    , m_hasHoles(p["uHasHoles"])
    , m_cellHoles(p["uCellHoles"])
    , m_streamed(p["uStreamed"])
    , m_tiles(p["uTiles"])
    , m_tileHoles(p["uTileHoles"])
    , m_tileSize(p["uTileSize"]) {}

void TerrainFieldUniforms::set(const LodQuadtree& tree, const glm::vec3& lodEye, bool hasHoles,
                               int streamedTileSize) const {
    m_heights.set(units::kHeights);
    m_fieldMax.set(glm::vec2(float(tree.width() - 1), float(tree.height() - 1)));
    m_origin.set(tree.origin());
    m_spacing.set(tree.spacing());
    m_lodEye.set(lodEye);
    m_lodHeights.set(units::kLodHeights);
    m_lodSpacing.set(float(tree.lodSpacing()));
    m_lodVerticalWeight.set(LodQuadtree::kLodVerticalWeight);
    m_lodLast.set(glm::vec2(float(tree.lodGridX() - 2), float(tree.lodGridZ() - 2)));
    m_hasHoles.set(hasHoles);
    m_cellHoles.set(units::kCellHoles);
    m_streamed.set(streamedTileSize > 0);
    m_tiles.set(units::kHeightTiles);
    m_tileHoles.set(units::kHeightTileHoles);
    m_tileSize.set(float(streamedTileSize));
}

SceneDepthUniforms::SceneDepthUniforms(const gl::Program& p)
    : m_depth(p["uSceneDepth"])
    , m_params(p["uDepthParams"]) {}

void SceneDepthUniforms::set(const glm::mat4& projection) const {
    m_depth.set(units::kSceneDepth);
    m_params.set(glm::vec2(projection[2][2], projection[3][2]));
}

WaterSurfaceUniforms::WaterSurfaceUniforms(const gl::Program& p)
    : detailNormals(p["uDetailNormals"])
    , detailNormalMap(p["uDetailNormalMap"])
    , detailScale(p["uDetailScale"])
    , detailStrength(p["uDetailStrength"])
    , detailOffsetA(p["uDetailOffsetA"])
    , detailOffsetB(p["uDetailOffsetB"])
    , refraction(p["uRefraction"])
    , sceneColour(p["uSceneColour"])
    , sceneDepth(p)
    , refractionDistortion(p["uRefractionDistortion"])
    , absorption(p["uAbsorption"])
    , foam(p["uFoam"])
    , foamDepth(p["uFoamDepth"])
    , foamCrest(p["uFoamCrest"])
    , microfacet(p["uMicrofacet"])
    , roughness(p["uRoughness"]) {}

TerrainProgram::TerrainProgram(const std::vector<gl::FixedBool>& fixed)
    : program(gl::Program::create({{"terrain.vert", {}}, {"terrain.frag", {}}}, {}, fixed))
    , field(program)
    , shadow(program)
    , textured(program["uTextured"])
    , colour(program["uColour"])
    , detail(program["uDetail"])
    , detailLevel(program["uDetailLevel"])
    , coastHeight(program["uCoastHeight"])
    , snowHeight(program["uSnowHeight"])
    , material(program)
    , specularHighlight(program["uSpecularHighlight"])
    , debugLevels(program["uDebugLevels"])
    , sky(program["uSky"])
    , layered(program["uLayered"])
    , fragmentNormals(program["uFragmentNormals"])
    , differenceTexture(program["uDifferenceTexture"])
    , heightDifferences(program["uHeightDifferences"])
    , differenceScale(program["uDifferenceScale"])
    , splat(program["uSplat"])
    , splatMap(program["uSplatMap"])
    , layerMaps(program["uLayerMaps"])
    , layerMap(program["uLayerMap"])
    , layerMapScale(program["uLayerMapScale"]) {
    checkComplete(program, true);
}

TerrainDepthProgram::TerrainDepthProgram(const std::vector<gl::FixedBool>& fixed)
    : program(
          gl::Program::create({{"terrain_depth.vert", {}}, {"terrain_depth.frag", {}}}, {}, fixed))
    , field(program)
    , viewProjection(program["uDepthViewProjection"]) {
    checkComplete(program, false);
}

WaterProgram::WaterProgram(const std::vector<gl::FixedBool>& fixed)
    : program(gl::Program::create({{"water.vert", {}}, {"water.frag", {}}}, {}, fixed))
    , shadow(program)
    , waves(program)
    , level(program["uLevel"])
    , extent(program["uExtent"])
    , textureRepeat(program["uTextureRepeat"])
    , scroll(program["uScroll"])
    , tint(program["uTint"])
    , material(program)
    , terrainReflection(program["uTerrainReflection"])
    , skyReflection(program["uSkyReflection"])
    , fresnel(program["uFresnel"])
    , fresnelF0(program["uFresnelF0"])
    , distortion(program["uDistortion"])
    , texture(program["uTexture"])
    , sky(program["uSky"])
    , reflection(program["uReflection"])
    , haveReflection(program["uHaveReflection"])
    , depthEffects(program["uDepthEffects"])
    , shallowTint(program["uShallowTint"])
    , depthFalloff(program["uDepthFalloff"])
    , clarity(program["uClarity"])
    , terrainHeights(program["uTerrainHeights"])
    , terrainFieldMax(program["uTerrainFieldMax"])
    , terrainOrigin(program["uTerrainOrigin"])
    , terrainSpacing(program["uTerrainSpacing"])
    , surface(program) {
    checkComplete(program, true);
}

ParticleProgram::ParticleProgram(const std::vector<gl::FixedBool>& fixed)
    : program(gl::Program::create({{"particle.vert", {}}, {"particle.frag", {}}}, {}, fixed))
    , sprite(program["uSprite"])
    , colour(program["uColour"])
    , sizeScale(program["uSizeScale"])
    , minSize(program["uMinSize"])
    , maxSize(program["uMaxSize"])
    , aspect(program["uAspect"])
    , worldSized(program["uWorldSized"])
    , worldSize(program["uWorldSize"])
    , pixelsPerUnit(program["uPixelsPerUnit"])
    , streaks(program["uStreaks"])
    , streakDirection(program["uStreakDirection"])
    , streakWidth(program["uStreakWidth"])
    , streakLength(program["uStreakLength"])
    , nearFade(program["uNearFade"])
    , soft(program["uSoft"])
    , softDistance(program["uSoftDistance"])
    , sceneDepthTexel(program["uSceneDepthTexel"])
    , rainProfile(program["uRainProfile"])
    , sceneDepth(program) {
    checkComplete(program, true);
}

ParticleCompositeProgram::ParticleCompositeProgram()
    : program(gl::Program::fromFiles("fullscreen.vert", "particle_composite.frag"))
    , layer(program["uLayer"])
    , layerTint(program["uLayerTint"]) {
    checkComplete(program, false);
}

SkyDrawProgram::SkyDrawProgram(const std::vector<gl::FixedBool>& fixed)
    : program(gl::Program::create({{"skybox.vert", {}}, {"skybox.frag", {}}}, {}, fixed))
    , viewRotation(program["uViewRotation"])
    , projection(program["uProjection"])
    , scaleRatio(program["uScaleRatio"])
    , sky(program["uSky"])
    , fogEnabled(program["uSkyFogEnabled"])
    , fogColour(program["uSkyFogColour"])
    , fogSkyBlend(program["uFogSkyBlend"])
    , sunDisc(program["uSunDisc"])
    , toSun(program["uToSun"])
    , sunCos(program["uSunCos"])
    , sunRadiance(program["uSunRadiance"])
    , clouds(program["uClouds"])
    , cloudCover(program["uCloudCover"])
    , cloudOffset(program["uCloudOffset"])
    , cloudLight(program["uCloudLight"]) {
    checkComplete(program, false);
}

SkyProceduralBakeProgram::SkyProceduralBakeProgram()
    : program(gl::Program::fromFiles("fullscreen.vert", "sky_procedural.frag"))
    , face(program["uFace"])
    , toSun(program["uToSun"])
    , zenith(program["uZenith"])
    , horizon(program["uHorizon"])
    , ground(program["uGround"])
    , sunColour(program["uSunColour"])
    , sunCos(program["uSunCos"]) {
    checkComplete(program, false);
}

SkyPreethamBakeProgram::SkyPreethamBakeProgram()
    : program(gl::Program::fromFiles("fullscreen.vert", "sky_preetham.frag"))
    , face(program["uFace"])
    , scaleRatio(program["uScaleRatio"])
    , toSun(program["uToSun"])
    , perezA(program["uPerezA"])
    , perezB(program["uPerezB"])
    , perezC(program["uPerezC"])
    , perezD(program["uPerezD"])
    , perezE(program["uPerezE"])
    , zenithScale(program["uZenithScale"])
    , brightness(program["uBrightness"])
    , ground(program["uGround"])
    , whiteBalance(program["uWhiteBalance"]) {
    checkComplete(program, false);
}

SkyPanoramaBakeProgram::SkyPanoramaBakeProgram()
    : program(gl::Program::fromFiles("fullscreen.vert", "sky_panorama.frag"))
    , face(program["uFace"])
    , panorama(program["uPanorama"]) {
    checkComplete(program, false);
}

PostProgram::PostProgram(const std::vector<gl::FixedBool>& fixed)
    : program(gl::Program::create({{"fullscreen.vert", {}}, {"post.frag", {}}}, {}, fixed))
    , hdr(program["uHdr"])
    , exposure(program["uExposure"])
    , aces(program["uAces"])
    , fxaa(program["uFxaa"])
    , texel(program["uTexel"])
    , layered(program["uLayered"])
    , layer(program["uLayer"])
    , layerTint(program["uLayerTint"]) {
    checkComplete(program, false);
}

MeshProgram::MeshProgram()
    : program(gl::Program::fromFiles("mesh.vert", "mesh.frag"))
    , model(program["uModel"])
    , viewProjection(program["uViewProjection"])
    , texture(program["uTexture"])
    , tint(program["uTint"])
    , lit(program["uLit"])
    , toLight(program["uToLight"])
    , lightColour(program["uLightColour"])
    , eye(program["uEye"])
    , material(program) {
    checkComplete(program, false);
}

} // namespace terrain::detail
