#include <terrain/RainDesc.hpp>

#include "core/DescCheck.hpp"
#include "core/DescEnums.hpp"

namespace terrain {

void RainDesc::validate() const {
    using namespace detail;
    checkPositive("weather.rain.count", count);
    checkFinite("weather.rain.spawnHeight", spawnHeight);
    checkNonNegative("weather.rain.spawnHeightJitter", spawnHeightJitter);
    checkNonNegative("weather.rain.radius", radius);
    checkEnum("weather.rain.distribution", distribution);
    checkPositive("weather.rain.speed", speed);
    checkFinite("weather.rain.direction", direction);
    // A drop that does not descend never dies, so its lifetime would be infinite.
    if (!(direction.y < 0.0f)) {
        failField("weather.rain.direction", "pointing down (y < 0)", direction);
    }
    checkFinite("weather.rain.colour", colour);
    checkFinite("weather.rain.waterLevel", waterLevel);
    checkFinite("weather.rain.surfaceOffset", surfaceOffset);
    checkPositive("weather.rain.groundQueryStep", groundQueryStep);
    checkNonNegative("weather.rain.pointSizeScale", pointSizeScale);
    checkNonNegative("weather.rain.minPointSize", minPointSize);
    if (!(maxPointSize >= minPointSize) || !std::isfinite(maxPointSize)) {
        failField("weather.rain.maxPointSize", ">= minPointSize = " + formatValue(minPointSize),
                  maxPointSize);
    }
}

} // namespace terrain
