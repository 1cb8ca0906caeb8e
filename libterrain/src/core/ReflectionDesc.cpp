#include <terrain/Error.hpp>
#include <terrain/ReflectionDesc.hpp>

#include "core/DescCheck.hpp"

#include <cmath>
#include <string>

namespace terrain {

void ReflectionDesc::validate() const {
    using namespace detail;
    if (!(resolutionScale > 0.0f && resolutionScale <= 4.0f)) {
        failField("reflection.resolutionScale", "in (0, 4]", resolutionScale);
    }
    if (width < 0 || height < 0 || width > 16384 || height > 16384 ||
        (width == 0) != (height == 0)) {
        throw Error(ErrorCode::InvalidValue,
                    "reflection.width and reflection.height must both be 0 (use resolutionScale) "
                    "or both in 1..16384, got " +
                        std::to_string(width) + "x" + std::to_string(height));
    }
    if (!std::isfinite(clipOffset) || std::abs(clipOffset) > 10.0f) {
        failField("reflection.clipOffset", "finite and within +-10", clipOffset);
    }
}

} // namespace terrain
