#include <terrain/Error.hpp>
#include <terrain/TerrainDesc.hpp>

#include "core/DescCheck.hpp"

#include <cmath>
#include <string>

namespace terrain {

void TerrainDesc::validate() const {
    heightfield.validate();
    if (heightmap.empty()) {
        island.validate();
    }
    using namespace detail;
    checkPositive("terrain.detailLevel", detailLevel);
    checkRange("terrain.ambient", ambient, 0.0f, 1.0f);
    checkRange("terrain.diffuse", diffuse, 0.0f, 1.0f);
    checkRange("terrain.specular", specular, 0.0f, 1.0f);
    checkRange("terrain.shininess", shininess, 1.0f, 4096.0f);
    checkFinite("terrain.coastHeight", coastHeight);
    checkFinite("terrain.snowHeight", snowHeight);
    checkPositive("terrain.layerMapScale", layerMapScale);
    lodTree.validate();
    lod.validate();
}

} // namespace terrain
