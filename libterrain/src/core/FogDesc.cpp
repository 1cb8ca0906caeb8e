#include <terrain/FogDesc.hpp>

#include "core/DescCheck.hpp"
#include "core/DescEnums.hpp"

namespace terrain {

void FogDesc::validate() const {
    using namespace detail;
    checkPositive("weather.fog.maxAlive", maxAlive);
    checkNonNegative("weather.fog.spawnRate", spawnRate);
    checkPositive("weather.fog.lifespan", lifespan);
    checkNonNegative("weather.fog.radius", radius);
    checkEnum("weather.fog.distribution", distribution);
    checkFinite("weather.fog.waterLevel", waterLevel);
    checkFinite("weather.fog.heightAboveWater", heightAboveWater);
    checkNonNegative("weather.fog.maxDriftSpeed", maxDriftSpeed);
    checkNonNegative("weather.fog.fadeIn", fadeIn);
    checkNonNegative("weather.fog.fadeOut", fadeOut);
    checkNonNegative("weather.fog.size", size);
    checkPositive("weather.fog.worldSize", worldSize);
    checkFinite("weather.fog.colour", glm::vec3(colour));
    checkFinite("weather.fog.colour.a", colour.a);
}

} // namespace terrain
