#pragma once

#include <glm/vec3.hpp>

#include <cmath>

namespace terrain::detail {

// The smooth unit normal at grid point (i, j) of a width x height grid of heights `at(row,
// column)` whose points lie `spacingX` and `spacingZ` apart: central differences, one-sided at
// the border. Heightfield::normal and the tiled export's windows (export/TileSamples, a level
// of a tile source) share it, so a window of full resolution gives the field's normals bit for
// bit (and detail::writeVertexRows does the same arithmetic in its tight loop).
template <class At>
glm::vec3 gridNormal(int i, int j, int width, int height, float spacingX, float spacingZ,
                     const At& at) {
    const float invDx1 = 1.0f / spacingX;
    const int iu = i > 0 ? i - 1 : i;
    const int id = i < height - 1 ? i + 1 : i;
    const float invDz = 1.0f / (float(id - iu) * spacingZ);
    float dx = 0.0f;
    if (j == 0) {
        dx = (at(i, 1) - at(i, 0)) * invDx1;
    } else if (j == width - 1) {
        dx = (at(i, j) - at(i, j - 1)) * invDx1;
    } else {
        dx = (at(i, j + 1) - at(i, j - 1)) * (0.5f * invDx1);
    }
    const float dz = (at(id, j) - at(iu, j)) * invDz;
    const float inv = 1.0f / std::sqrt(dx * dx + dz * dz + 1.0f);
    return {-dx * inv, inv, -dz * inv};
}

} // namespace terrain::detail
