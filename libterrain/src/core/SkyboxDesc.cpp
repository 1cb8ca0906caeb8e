#include <terrain/Error.hpp>
#include <terrain/SkyboxDesc.hpp>

#include "core/DescCheck.hpp"
#include "core/DescEnums.hpp"

#include <cmath>
#include <string>

namespace terrain {

void SkyboxDesc::validate() const {
    using namespace detail;
    checkRange("skybox.bakedFaceSize", bakedFaceSize, 1, 8192);
    if (!(sunAngularRadius > 0.0f && sunAngularRadius < 1.5f)) {
        failField("skybox.sunAngularRadius", "in (0, 1.5) radians", sunAngularRadius);
    }
    checkEnum("skybox.model", model);
    if (!(turbidity >= 1.7f && turbidity <= 10.0f)) {
        failField("skybox.turbidity", "in [1.7, 10]", turbidity);
    }
    checkPositive("skybox.skyBrightness", skyBrightness);
    checkPositive("skybox.sunBrightness", sunBrightness);
    if (!(cloudCover >= 0.0f && cloudCover <= 1.0f)) {
        failField("skybox.cloudCover", "in [0, 1]", cloudCover);
    }
    checkFinite("skybox.cloudSpeed", cloudSpeed);
    checkPositive("skybox.hazeDistance", hazeDistance.value());
    if (!(scaleRatio.x > 0.0f && scaleRatio.y > 0.0f && scaleRatio.z > 0.0f)) {
        failField("skybox.scaleRatio", "> 0 in every component", scaleRatio);
    }
    int given = 0;
    for (std::size_t i = 0; i < faces.size(); ++i) {
        given += faces[i].empty() ? 0 : 1;
        if (faces[i].empty() && i != 3 && given > 0) {
            throw Error(ErrorCode::InvalidValue,
                        "skybox.faces[" + std::to_string(i) +
                            "] is empty; only the bottom face (-Y, index 3) may be left out");
        }
    }
    if (given > 0 && faces[0].empty()) {
        throw Error(ErrorCode::InvalidValue,
                    "skybox.faces[0] is empty; only the bottom face (-Y, index 3) may be left out");
    }
}

} // namespace terrain
