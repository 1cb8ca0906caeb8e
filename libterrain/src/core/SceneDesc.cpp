#include <terrain/SceneDesc.hpp>

namespace terrain {

void SceneDesc::validate() const {
    camera.validate();
    light.validate();
    skybox.validate();
    terrain.validate();
    water.validate();
    reflection.validate();
    shadow.validate();
}

} // namespace terrain
