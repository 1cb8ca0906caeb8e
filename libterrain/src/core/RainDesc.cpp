#include <terrain/RainDesc.hpp>

#include "core/DescCheck.hpp"

namespace terrain {

void RainDesc::validate() const {
    using namespace detail;
    checkPositive("rain.count", count);
    checkFinite("rain.spawnHeight", spawnHeight);
    checkNonNegative("rain.spawnHeightJitter", spawnHeightJitter);
    checkNonNegative("rain.radius", radius);
    if (distribution != SpawnDistribution::UniformDisc &&
        distribution != SpawnDistribution::CentreBiased) {
        failField("rain.distribution", "UniformDisc or CentreBiased",
                  static_cast<int>(distribution));
    }
    checkPositive("rain.speed", speed);
    checkFinite("rain.direction", direction);
    // A drop that does not descend never dies, so its lifetime would be infinite.
    if (!(direction.y < 0.0f)) {
        failField("rain.direction", "pointing down (y < 0)", direction);
    }
    checkFinite("rain.colour", colour);
    checkFinite("rain.waterLevel", waterLevel);
    checkFinite("rain.surfaceOffset", surfaceOffset);
    checkPositive("rain.groundQueryStep", groundQueryStep);
    checkNonNegative("rain.pointSizeScale", pointSizeScale);
    checkNonNegative("rain.minPointSize", minPointSize);
    if (!(maxPointSize >= minPointSize) || !std::isfinite(maxPointSize)) {
        failField("rain.maxPointSize", ">= minPointSize = " + formatValue(minPointSize),
                  maxPointSize);
    }
}

} // namespace terrain
