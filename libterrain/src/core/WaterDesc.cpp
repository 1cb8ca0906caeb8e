#include <terrain/Error.hpp>
#include <terrain/WaterDesc.hpp>

#include "core/DescCheck.hpp"

#include <cmath>
#include <string>

namespace terrain {

void WaterDesc::validate() const {
    using namespace detail;
    checkFinite("water.level", level);
    checkPositive("water.horizontalScale", horizontalScale);
    checkRange("water.grid", grid, 1, 4096);
    checkFinite("water.speed", speed);
    checkPositive("water.textureRepeat", textureRepeat);
    checkRange("water.ambient", ambient, 0.0f, 1.0f);
    checkRange("water.diffuse", diffuse, 0.0f, 1.0f);
    checkRange("water.specular", specular, 0.0f, 1.0f);
    checkRange("water.terrainReflectionStrength", terrainReflectionStrength, 0.0f, 1.0f);
    checkRange("water.skyboxReflectionStrength", skyboxReflectionStrength, 0.0f, 1.0f);
    checkRange("water.fresnelF0", fresnelF0, 0.0f, 1.0f);
    checkRange("water.shininess", shininess, 1.0f, 4096.0f);
    checkNonNegative("water.depthFalloff", depthFalloff);
    checkNonNegative("water.clarity", clarity);
    checkNonNegative("water.shallowTint", shallowTint);
    checkRange("water.reflectionDistortion", reflectionDistortion, 0.0f, 1.0f);
    checkNonNegative("water.tint", tint);
    checkPositive("water.detailScale", detailScale);
    checkRange("water.detailStrength", detailStrength, 0.0f, 2.0f);
    checkFinite("water.detailSpeed", detailSpeed);
    checkRange("water.refractionDistortion", refractionDistortion, 0.0f, 1.0f);
    checkNonNegative("water.absorption", absorption);
    checkNonNegative("water.foamDepth", foamDepth);
    checkRange("water.foamCrest", foamCrest, 0.0f, 1.0f);
    checkRange("water.roughness", roughness, 0.01f, 1.0f);
    try {
        waves.validate();
    } catch (const Error& e) {
        throw Error(std::string("water.") + e.what(), e.code());
    }
}

} // namespace terrain
