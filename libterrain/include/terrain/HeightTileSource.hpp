#pragma once

#include <terrain/HeightTile.hpp>
#include <terrain/HeightTileKey.hpp>
#include <terrain/HeightTileSourceInfo.hpp>
#include <terrain/HeightfieldDesc.hpp>
#include <terrain/IslandDesc.hpp>

#include <filesystem>
#include <memory>
#include <span>

namespace terrain {

class Heightfield;

// A heightfield read a tile at a time, at levels of detail, for terrain bigger than memory: the
// streaming terrain and tiled export ask for the tiles they need and never hold the whole field.
//
// Tiling: level L has grid points every 2^L samples. Tile (L, x, z) spans the grid points
// x * tileSize .. (x + 1) * tileSize along x (and likewise z) of its level, so neighbours share
// their edge points, plus one point of apron on every side; tile sample (a, b), 0 <= a, b <=
// tileSize + 2, is the height at source sample
//   column = (x * tileSize + a - 1) * 2^L,  row = (z * tileSize + b - 1) * 2^L
// clamped into the field (the field's border repeats beyond it, as a clamped texture does).
// Level 0 holds the samples themselves; coarser levels are the source's own reduction (a file's
// overviews, the island's noise at the point).
class HeightTileSource {
public:
    virtual ~HeightTileSource() = default;

    // A raster file (what HeightfieldSource::open reads: GDAL for georeferenced rasters, whose
    // overviews serve the coarse levels, OpenImageIO for plain images). `desc` maps samples to
    // heights as for Heightfield::load, except that normalize is refused: the range is unknown
    // until every sample is read. Never reads the whole raster, so desc.maxBytes does not limit
    // it. tileSize 0 means kDefaultTileSize. Throws Error naming the file or the field.
    static std::unique_ptr<HeightTileSource>
    open(const std::filesystem::path& path, const HeightfieldDesc& desc = {}, int tileSize = 0);
    // A heightfield already in memory: tiles hold exactly its samples (holes as NaN).
    static std::unique_ptr<HeightTileSource>
    fromHeightfield(std::shared_ptr<const Heightfield> field, int tileSize = 0);
    // The procedural island made a tile at a time, at any size: the same shape as
    // generateIsland(desc), its heights normalised to desc's range by a coarse scan rather than
    // the exact extremes, so they may pass minHeight and maxHeight by a little.
    static std::unique_ptr<HeightTileSource> island(const IslandDesc& desc, int tileSize = 0);

    static constexpr int kDefaultTileSize = 128;

    const HeightTileSourceInfo& info() const { return m_info; }

    // The tile `key`: thread-safe, so several workers may read at once. Throws Error naming the
    // source and the tile when the key is outside the tiling or the read fails.
    HeightTile read(const HeightTileKey& key) const;

protected:
    // The world heights (NaN at holes) at grid points (column0 + a * step, row0 + b * step),
    // 0 <= a, b < count, clamped into the field, into out (count * count floats). Called from any
    // thread. Throws Error naming the source.
    virtual void readPoints(int column0, int row0, int step, int count,
                            std::span<float> out) const = 0;
    // Checks tileSize and fills info().tileSize and info().levels from width and height.
    void setTiling(int tileSize);

    HeightTileSourceInfo m_info;
};

} // namespace terrain
