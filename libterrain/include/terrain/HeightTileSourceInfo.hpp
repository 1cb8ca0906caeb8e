#pragma once

#include <terrain/Georeference.hpp>

#include <glm/vec2.hpp>

#include <optional>
#include <string>

namespace terrain {

// What a HeightTileSource knows before any tile is read: the field it tiles, in the world frame
// of Heightfield (spacing, origin, georeference mean the same), and its tiling.
struct HeightTileSourceInfo {
    // The source's name in messages (usually its path).
    std::string name{};
    // Samples per row and rows at full resolution.
    int width = 0;
    int height = 0;
    // World distance between samples along x and z, and the world (x, z) of sample (0, 0).
    glm::vec2 spacing{1.0f};
    glm::vec2 origin{0.0f};
    std::optional<Georeference> georeference{};
    // Quads per tile side at every level (a power of two); a tile holds tileSize + 3 samples a
    // side (HeightTile::samples).
    int tileSize = 0;
    // Levels 0..levels - 1; the top level is one tile over the whole field.
    int levels = 0;
    // Lowest and highest height of the field as far as it is known without reading every
    // sample: exact for a heightfield in memory, from a coarse scan for the island, and for a
    // file from its top level's tile (whose overviews average the peaks lower) when its overviews
    // make that tile cheap; a file without them would be read whole for it, so its range is
    // unknown (heightRangeKnown false, both 0) until tiles are read. Tiles carry exact bounds.
    bool heightRangeKnown = false;
    float minHeight = 0.0f;
    float maxHeight = 0.0f;

    // Tiles along x and z at a level.
    int tilesX(int level) const { return tilesAlong(width, level); }
    int tilesZ(int level) const { return tilesAlong(height, level); }
    // Source samples between neighbouring grid points of a level: 2^level.
    static int step(int level) { return 1 << level; }

private:
    int tilesAlong(int samples, int level) const {
        const long long span = static_cast<long long>(tileSize) << level;
        return int((static_cast<long long>(samples) - 1 + span - 1) / span);
    }
};

} // namespace terrain
