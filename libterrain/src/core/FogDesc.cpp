#include <terrain/FogDesc.hpp>

#include "core/DescCheck.hpp"

namespace terrain {

void FogDesc::validate() const {
    using namespace detail;
    checkPositive("fog.maxAlive", maxAlive);
    checkNonNegative("fog.spawnRate", spawnRate);
    checkPositive("fog.lifespan", lifespan);
    checkNonNegative("fog.radius", radius);
    if (distribution != SpawnDistribution::UniformDisc &&
        distribution != SpawnDistribution::CentreBiased) {
        failField("fog.distribution", "UniformDisc or CentreBiased",
                  static_cast<int>(distribution));
    }
    checkFinite("fog.waterLevel", waterLevel);
    checkFinite("fog.heightAboveWater", heightAboveWater);
    checkNonNegative("fog.maxDriftSpeed", maxDriftSpeed);
    checkNonNegative("fog.fadeIn", fadeIn);
    checkNonNegative("fog.fadeOut", fadeOut);
    checkNonNegative("fog.size", size);
    checkPositive("fog.worldSize", worldSize);
    checkFinite("fog.colour", glm::vec3(colour));
    checkFinite("fog.colour.a", colour.a);
}

} // namespace terrain
