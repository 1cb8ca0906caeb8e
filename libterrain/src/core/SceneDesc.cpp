#include <terrain/SceneDesc.hpp>

namespace terrain {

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
}

} // namespace terrain
