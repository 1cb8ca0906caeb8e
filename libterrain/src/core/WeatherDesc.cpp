#include <terrain/Error.hpp>
#include <terrain/WeatherDesc.hpp>

#include "core/DescCheck.hpp"

#include <cmath>
#include <string>

namespace terrain {

void WeatherDesc::validate() const {
    using namespace detail;
    rain.validate();
    fog.validate();
    if (!(distanceFog.start >= 0.0f) || !std::isfinite(distanceFog.start)) {
        failField("weather.distanceFog.start", "finite and >= 0", distanceFog.start);
    }
    if (!(distanceFog.end > distanceFog.start) || !std::isfinite(distanceFog.end)) {
        failField("weather.distanceFog.end",
                  "finite and > weather.distanceFog.start = " + formatValue(distanceFog.start),
                  distanceFog.end);
    }
    checkRange("weather.distanceFog.skyBlend", distanceFog.skyBlend, 0.0f, 1.0f);
    checkNonNegative("weather.distanceFog.heightDensity", distanceFog.heightDensity);
    checkNonNegative("weather.distanceFog.heightFalloff", distanceFog.heightFalloff);
    if (!(rainAspect > 0.0f && rainAspect <= 1.0f)) {
        failField("weather.rainAspect", "in (0, 1]", rainAspect);
    }
    checkPositive("weather.rainSoftDistance", rainSoftDistance);
    checkPositive("weather.fogSoftDistance", fogSoftDistance);
    checkRange("weather.fogDownsample", fogDownsample, 1, 16);
    checkRange("weather.rainStreakWidth", rainStreakWidth, 1.0f, 64.0f);
    checkRange("weather.rainStreakLength", rainStreakLength, 1.0f, 4096.0f);
    checkNonNegative("weather.rainNearFade", rainNearFade);
}

} // namespace terrain
