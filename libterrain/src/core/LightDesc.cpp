#include <terrain/Error.hpp>
#include <terrain/LightDesc.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <string>

namespace terrain {

glm::vec3 LightDesc::toLight() const {
    return glm::normalize(position.value());
}

void LightDesc::validate() const {
    const float length = glm::length(position.value());
    if (!(length > 0.0f) || !std::isfinite(length)) {
        throw Error(ErrorCode::InvalidValue,
                    "light.position must be finite and not the origin (the sun shines from it "
                    "toward the origin)");
    }
    for (int i = 0; i < 3; ++i) {
        if (!(colour[i] >= 0.0f) || !std::isfinite(colour[i])) {
            throw Error(ErrorCode::InvalidValue, "light.colour components must be finite and >= 0");
        }
    }
    if (!(intensity >= 0.0f) || !std::isfinite(intensity)) {
        throw Error(ErrorCode::InvalidValue,
                    "light.intensity must be finite and >= 0, got " + std::to_string(intensity));
    }
    if (!(markerSize > 0.0f)) {
        throw Error(ErrorCode::InvalidValue,
                    "light.markerSize must be > 0, got " + std::to_string(markerSize.value()));
    }
}

} // namespace terrain
