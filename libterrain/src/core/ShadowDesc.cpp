#include <terrain/Error.hpp>
#include <terrain/ShadowDesc.hpp>

#include "core/DescCheck.hpp"

#include <cmath>
#include <string>

namespace terrain {

void ShadowDesc::validate() const {
    using namespace detail;
    checkRange("shadow.resolution", resolution, 16, 16384);
    if (!(bias >= 0.0f && bias < 0.5f)) {
        failField("shadow.bias", "in [0, 0.5)", bias);
    }
    if (!(slopeBias >= 0.0f && slopeBias < 0.5f)) {
        failField("shadow.slopeBias", "in [0, 0.5)", slopeBias);
    }
    checkRange("shadow.pcfRadius", pcfRadius, 0, 4);
    checkRange("shadow.strength", strength, 0.0f, 1.0f);
}

} // namespace terrain
