#include <terrain/SceneDesc.hpp>

namespace terrain {

SceneDesc SceneDesc::referenceAssets(const std::filesystem::path& folder) {
    return referenceData(folder).withReferenceLook().pinned();
}

SceneDesc SceneDesc::referenceData(const std::filesystem::path& folder) {
    SceneDesc desc;
    desc.terrain.heightmap = folder / "heightmap.bmp";
    desc.terrain.colourTexture = folder / "terrain.bmp";
    desc.terrain.detailTexture = folder / "detail.bmp";
    desc.water.texture = folder / "water.bmp";
    desc.skybox = SkyboxDesc::referenceFaces(folder / "skybox");
    desc.weather.rainTexture = folder / "rain.png";
    desc.weather.fogTexture = folder / "fog.png";
    // The reference's camera, speeds and distances are for its own 12.75-unit map: kept as they
    // are rather than fitted to it.
    return desc.pinned();
}

SceneDesc SceneDesc::withReferenceLook() const {
    SceneDesc d = *this;
    d.post.hdr = false;
    d.post.fxaa = false;
    d.post.toneMapping = ToneMapping::None;
    d.post.exposure = 1.0f;
    d.skybox.model = SkyModel::Gradient;
    d.skybox.clouds = false;
    d.skybox.aerialPerspective = false;
    d.terrain.layeredMaterial = false;
    d.terrain.layerMaps = false;
    d.terrain.fragmentNormals = false;
    d.water.detailNormals = false;
    d.water.refraction = false;
    d.water.foam = false;
    d.water.microfacet = false;
    d.reflection.hdr = false;
    d.weather.softParticles = false;
    d.weather.rainStreaks = false;
    d.light.position = Fitted<glm::vec3>::follow(LightDesc::kReferenceLightPosition);
    d.light.skyLight = false;
    return d;
}

CameraDesc SceneDesc::cameraDesc() const {
    CameraDesc desc = camera;
    desc.waterLevel = water.level;
    return desc;
}

void SceneDesc::validate() const {
    camera.validate();
    light.validate();
    skybox.validate();
    terrain.validate();
    water.validate();
    reflection.validate();
    shadow.validate();
    weather.validate();
    post.validate();
}

} // namespace terrain
