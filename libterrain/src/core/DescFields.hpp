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
    v.field("collisionMargin", d.collisionMargin, "least eye height above terrain/water, units");
}

template <class V>
void describe(V& v, LightDesc& d) {
    v.field("position", d.position, "light position; the sun shines from here toward the origin");
    v.field("directional", d.directional, "true: a sun (directional); false: a point light");
    v.field("colour", d.colour, "linear RGB");
    v.field("intensity", d.intensity, "multiplies the colour");
    v.field("skyLight", d.skyLight,
            "ambient light from the Preetham sky, by normal (false: the light's colour evenly)");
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
    v.field("model", d.model, "the procedural sky: Preetham's daylight model or a gradient");
    v.field("turbidity", d.turbidity, "Preetham haziness, 1.7 (very clear) to 10 (hazy)");
    v.field("skyBrightness", d.skyBrightness,
            "Preetham radiance (kcd/m^2) to linear colour; 0.04: clear zenith about 0.2");
    v.field("sunBrightness", d.sunBrightness, "Preetham sun disc radiance at its centre, linear");
    v.field("clouds", d.clouds, "drifting procedural clouds over the Preetham sky");
    v.field("cloudCover", d.cloudCover, "share of the sky the clouds hide, 0 to 1");
    v.field("cloudSpeed", d.cloudSpeed, "cloud drift, cloud-layer heights per second");
    v.field("aerialPerspective", d.aerialPerspective,
            "terrain and water fade toward the sky's horizon with distance (Preetham sky)");
    v.field("hazeDistance", d.hazeDistance,
            "distance at which the haze hides 63% of what is behind it, units");
    v.field("zenithColour", d.zenithColour, "gradient sky overhead, linear RGB");
    v.field("horizonColour", d.horizonColour, "gradient sky at the horizon, linear RGB");
    v.field("groundColour", d.groundColour, "gradient sky below the horizon, linear RGB");
    v.field("sunColour", d.sunColour, "gradient sky's sun disc, linear RGB");
    v.field("sunAngularRadius", d.sunAngularRadius, "procedural sun disc radius, radians");
}

template <class V>
void describe(V& v, PostDesc& d) {
    v.field("hdr", d.hdr, "shade in linear HDR (RGBA16F), then tone map into the output");
    v.field("exposure", d.exposure, "multiplies the linear colour before tone mapping (hdr)");
    v.field("toneMapping", d.toneMapping, "HDR to display: ACES filmic (fitted) or a clamp");
    v.field("fxaa", d.fxaa, "FXAA anti-aliasing of the tone-mapped frame (hdr)");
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
    v.field("enabled", d.enabled, "draw the water (false: a dry terrain, no reflection pass)");
    v.field("level", d.level, "rest height of the water plane, units (0 for georeferenced data)");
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
    v.field("tint", d.tint, "multiplies the water texture (deep water), linear RGB");
    v.field("depthEffects", d.depthEffects,
            "tint by depth and let shallow water show the terrain below");
    v.field("shallowTint", d.shallowTint, "tint of shallow water, linear RGB");
    v.field("depthFalloff", d.depthFalloff, "per unit of depth: how fast the tint turns deep");
    v.field("clarity", d.clarity, "per unit of depth: how fast the water turns opaque");
    v.field("detailNormals", d.detailNormals, "two scrolling ripple normal maps on the waves");
    v.field("detailScale", d.detailScale, "world units per tile of the larger ripple map");
    v.field("detailStrength", d.detailStrength, "slope the ripples add (0..2)");
    v.field("detailSpeed", d.detailSpeed, "ripple drift, units per second");
    v.field("refraction", d.refraction,
            "the scene behind, bent and absorbed along the path under water (needs post.hdr)");
    v.field("refractionDistortion", d.refractionDistortion,
            "screen-space bend of the refraction by the surface slope");
    v.field("absorption", d.absorption, "per-channel extinction under water, times clarity");
    v.field("foam", d.foam, "foam in shallow water and on steep crests");
    v.field("foamDepth", d.foamDepth, "shoreline foam shows in water shallower than this, units");
    v.field("foamCrest", d.foamCrest, "crest foam where the waves' Jacobian falls below this");
    v.field("microfacet", d.microfacet, "sun glint from a GGX lobe (false: Phong highlight)");
    v.field("roughness", d.roughness, "the glint's GGX roughness (0.01..1)");
}

template <class V>
void describe(V& v, ReflectionDesc& d) {
    v.field("enabled", d.enabled, "render the planar terrain reflection");
    v.field("resolutionScale", d.resolutionScale, "target size as a fraction of the window");
    v.field("width", d.width, "fixed target width, pixels (0: use resolutionScale)");
    v.field("height", d.height, "fixed target height, pixels (0: use resolutionScale)");
    v.field("clipOffset", d.clipOffset,
            "how far below the water the clip plane lets geometry through, units");
    v.field("hdr", d.hdr, "store the reflection in RGBA16F (false: sRGB8, bright parts clip)");
}

template <class V>
void describe(V& v, HeightfieldDesc& d) {
    v.field("horizontalScale", d.horizontalScale,
            "units between samples of a plain image (0: 0.05, the reference's; georeferenced "
            "rasters: from the geotransform, leave 0)");
    v.field("verticalScale", d.verticalScale,
            "units per integer step or float unit (0: 5/255 for 8-bit, 5/65535 for 16-bit, 1 for "
            "float)");
    v.field("offset", d.offset, "units added after scaling (null: -2.4 for 8/16-bit, 0 for float)");
    v.field("normalize", d.normalize,
            "map the source's min..max onto normalizedLow..normalizedHigh");
    v.field("normalizedLow", d.normalizedLow, "world height of the lowest sample when normalizing");
    v.field("normalizedHigh", d.normalizedHigh,
            "world height of the highest sample when normalizing");
    v.field("verticalExaggeration", d.verticalExaggeration,
            "multiplies every height after the mapping (1: true scale)");
    v.field("band", d.band, "raster band of a GDAL source, 1-based (0: band 1)");
    v.field("maxBytes", d.maxBytes, "largest height storage accepted, bytes (0: 4 GiB)");
}

template <class V>
void describe(V& v, IslandDesc& d) {
    v.field("seed", d.seed, "noise seed; equal seeds give identical islands");
    v.field("width", d.width, "samples per row (0: 257)");
    v.field("height", d.height, "rows (0: width)");
    v.field("worldSize", d.worldSize, "extent along x, units (0: 12.8)");
    v.field("minHeight", d.minHeight, "sea floor at the border, units");
    v.field("maxHeight", d.maxHeight, "highest peak, units");
    v.field("octaves", d.octaves, "noise octaves (0: 8)");
    v.field("featureSize", d.featureSize,
            "wavelength of the coarsest octave, units (0: worldSize / 3)");
    v.field("ridgeWeight", d.ridgeWeight, "share of ridged noise, 0..1");
    v.field("threads", d.threads, "threads used to generate (0: all cores)");
}

template <class V>
void describe(V& v, LodQuadtreeDesc& d) {
    v.field("patchSize", d.patchSize, "quads per patch side, a power of two in 4..256 (0: 32)");
}

template <class V>
void describe(V& v, LodSettings& d) {
    v.field("finestRange", d.finestRange,
            "distance drawn at full resolution, units (0: from vertexSpacingPixels)");
    v.field("vertexSpacingPixels", d.vertexSpacingPixels,
            "on-screen spacing of vertices where each level ends, pixels");
    v.field("morphFraction", d.morphFraction, "share of each level's band spent morphing, (0, 1)");
    v.field("frustumCull", d.frustumCull, "skip patches outside the view");
}

template <class V>
void describe(V& v, TerrainStreamingDesc& d) {
    v.field("enabled", d.enabled,
            "read the heights from disk a tile at a time (rasters bigger than memory)");
    v.field("cpuBytes", d.cpuBytes, "most bytes of height tiles in memory");
    v.field("gpuBytes", d.gpuBytes, "most bytes of height tiles on the GPU");
    v.field("tileSize", d.tileSize, "quads per tile side, a power of two in 16..1024 (0: 128)");
    v.field("threads", d.threads, "threads reading tiles (0: 2)");
    v.field("residentLevels", d.residentLevels, "coarsest levels always held, 1..8");
    v.field("uploadsPerFrame", d.uploadsPerFrame, "tiles uploaded to the GPU per frame at most");
    v.field("fadeFrames", d.fadeFrames,
            "frames over which an arriving tile morphs in from its parent level (0: pop), 0..240");
}

template <class V>
void describe(V& v, TerrainDesc& d) {
    v.field("heightmap", d.heightmap,
            "a DEM GDAL reads (GeoTIFF, .hgt, ...) or a height image (8/16-bit or float); \"\": "
            "the procedural island");
    v.object("heightfield", d.heightfield, "how samples become world heights");
    v.object("island", d.island, "the procedural island, when heightmap is \"\"");
    v.field("colourTexture", d.colourTexture,
            "colour image stretched once over the terrain; \"\": height/slope colouring");
    v.field("detailTexture", d.detailTexture,
            "detail image tiled detailLevel times; \"\": procedural noise");
    v.field("detailLevel", d.detailLevel, "detail texture repeats across the terrain");
    v.field("ambient", d.ambient, "Phong ambient strength");
    v.field("diffuse", d.diffuse, "Phong diffuse strength");
    v.field("specular", d.specular, "Phong specular strength");
    v.field("shininess", d.shininess, "Phong shininess exponent");
    v.field("coastHeight", d.coastHeight, "procedural colouring: sand below this height, units");
    v.field("snowHeight", d.snowHeight, "procedural colouring: snow above this height, units");
    v.field("layeredMaterial", d.layeredMaterial,
            "sand, grass, rock, snow as noise-blended layers (false: smooth bands)");
    v.field("fragmentNormals", d.fragmentNormals,
            "normals at sample resolution per fragment (false: per vertex)");
    v.field("fragmentNormalTexture", d.fragmentNormalTexture,
            "fragment normals from a texture of height differences, 1 tap (false: 4 of heights)");
    v.field("splatMap", d.splatMap,
            "RGBA weights of sand, grass, rock, snow stretched over the terrain; \"\": rules");
    v.field("layerMaps", d.layerMaps,
            "per-layer normal, shade and height maps on the layered material, triplanar on cliffs");
    v.field("layerMapScale", d.layerMapScale, "world size of one tile of the layer maps, units");
    v.field("layerMapFolder", d.layerMapFolder,
            "folder of layer-{sand,grass,rock,snow}.png maps; \"\": procedural ones");
    v.object("lodTree", d.lodTree, "level-of-detail tree shape");
    v.object("lod", d.lod, "level-of-detail selection");
    v.object("streaming", d.streaming, "heights streamed from disk a tile at a time");
}

template <class V>
void describe(V& v, ShadowDesc& d) {
    v.field("enabled", d.enabled, "render the sun's shadow map of the terrain");
    v.field("resolution", d.resolution, "shadow map edge, texels");
    v.field("bias", d.bias, "constant depth bias, depth-map units");
    v.field("slopeBias", d.slopeBias, "extra bias times tan(angle to the light)");
    v.field("pcfRadius", d.pcfRadius,
            "PCF kernel radius, texels: (2r + 1)^2 hardware-filtered taps");
    v.field("strength", d.strength, "how much diffuse light a shadow removes, 0..1");
}

// The water level of rain, fog and camera collision is water.level (Scene copies it), so it is
// not a key of its own.
template <class V>
void describe(V& v, RainDesc& d) {
    v.field("count", d.count, "drops alive at all times");
    v.field("spawnHeight", d.spawnHeight, "lowest spawn height, world y");
    v.field("spawnHeightJitter", d.spawnHeightJitter, "spawn y is spawnHeight plus up to this");
    v.field("radius", d.radius, "spawn disc radius around the camera, units");
    v.field("distribution", d.distribution,
            "spawn radius law: \"uniformDisc\" (r = R sqrt(u), the reference) or \"centreBiased\" "
            "(r = R u)");
    v.field("speed", d.speed, "fall speed, units/s");
    v.field("direction", d.direction, "fall direction (normalised; y < 0)");
    v.field("colour", d.colour, "linear RGB");
    v.field("surfaceOffset", d.surfaceOffset,
            "drops die this far above the water or terrain, units");
    v.field("groundQueryStep", d.groundQueryStep,
            "spacing of terrain samples along a drop's path, units");
    v.field("prewarm", d.prewarm, "start with drops spread along their paths");
    v.field("pointSizeScale", d.pointSizeScale, "billboard height = this / distance pixels ...");
    v.field("minPointSize", d.minPointSize, "... clamped to at least this many pixels ...");
    v.field("maxPointSize", d.maxPointSize, "... and at most this many");
    v.field("seed", d.seed, "random seed: the same seed gives the same drops");
}

template <class V>
void describe(V& v, FogDesc& d) {
    v.field("maxAlive", d.maxAlive, "most fog particles alive at once");
    v.field("spawnRate", d.spawnRate,
            "new particles per second (the reference's 0.5 s interval = 2)");
    v.field("lifespan", d.lifespan, "seconds from spawn to death");
    v.field("radius", d.radius, "spawn disc radius around the camera, units");
    v.field("distribution", d.distribution,
            "spawn radius law: \"uniformDisc\" or \"centreBiased\"");
    v.field("heightAboveWater", d.heightAboveWater, "spawn height above the water, units");
    v.field("maxDriftSpeed", d.maxDriftSpeed, "horizontal drift speed up to this, units/s");
    v.field("fadeIn", d.fadeIn, "seconds of fading in");
    v.field("fadeOut", d.fadeOut, "seconds of fading out");
    v.field("size", d.size, "largest billboard size, pixels (the reference's point size 1000)");
    v.field("worldSize", d.worldSize, "puff diameter, world units (nearer puffs are larger)");
    v.field("colour", d.colour, "linear RGBA; alpha times each particle's fade");
    v.field("prewarm", d.prewarm, "start with one lifespan simulated");
    v.field("seed", d.seed, "random seed");
}

template <class V>
void describe(V& v, FogState& d) {
    v.field("enabled", d.enabled, "apply distance fog while the weather is on");
    v.field("colour", d.colour, "fog colour, linear RGB");
    v.field("start", d.start, "distance where fog begins, units");
    v.field("end", d.end, "distance where fog is total, units");
    v.field("skyBlend", d.skyBlend, "how far the sky is washed toward the fog colour");
    v.field("heightDensity", d.heightDensity,
            "exponential height fog density at height 0 (0: off)");
    v.field("heightFalloff", d.heightFalloff, "height fog fall-off per unit of height");
}

template <class V>
void describe(V& v, WeatherDesc& d) {
    v.field("enabled", d.enabled, "weather on at start (the viewer's N key toggles it)");
    v.object("rain", d.rain, "rain particles");
    v.object("fog", d.fog, "fog particles");
    v.object("distanceFog", d.distanceFog, "distance fog on terrain, water and sky");
    v.field("rainTexture", d.rainTexture, "rain billboard image; \"\": procedural");
    v.field("fogTexture", d.fogTexture, "fog billboard image; \"\": procedural");
    v.field("rainAspect", d.rainAspect, "rain billboard width / height");
    v.field("softParticles", d.softParticles,
            "particles fade in front of the scene behind them (needs post.hdr)");
    v.field("rainSoftDistance", d.rainSoftDistance,
            "rain's fade over its last units of fall (in a Scene), or in front of what is behind "
            "it, units");
    v.field("fogSoftDistance", d.fogSoftDistance, "fog puffs' soft-particle fade distance, units");
    v.field("fogDownsample", d.fogDownsample,
            "soft fog puffs drawn at 1/N of the frame's resolution per side, then blended");
    v.field("rainStreaks", d.rainStreaks, "rain as thin streaks along the fall direction");
    v.field("rainStreakWidth", d.rainStreakWidth, "widest a streak gets, pixels");
    v.field("rainStreakLength", d.rainStreakLength, "longest a streak gets, pixels");
    v.field("rainNearFade", d.rainNearFade, "drops nearer than this fade out, units");
}

template <class V>
void describe(V& v, SceneDesc& d) {
    v.object("camera", d.camera, "the fly camera");
    v.object("light", d.light, "the light");
    v.object("skybox", d.skybox, "the sky");
    v.object("terrain", d.terrain, "the terrain");
    v.object("water", d.water, "the water surface");
    v.object("reflection", d.reflection, "the planar reflection pass");
    v.object("shadow", d.shadow, "the shadow pass");
    v.object("weather", d.weather, "rain, fog and distance fog");
    v.object("post", d.post, "HDR, tone mapping and anti-aliasing of the frame");
    v.field("clearColour", d.clearColour, "colour behind everything, linear RGB");
}

} // namespace terrain::detail
