#include <terrain/Error.hpp>
#include <terrain/HeightTileSource.hpp>
#include <terrain/Heightfield.hpp>

#include "core/FileHeightTileSource.hpp"
#include "core/HeightMapping.hpp"
#include "core/IslandShape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace terrain {

namespace {

// Tiles of a heightfield in memory: its own samples, holes as NaN like a file's.
class HeightfieldTileSource final : public HeightTileSource {
public:
    HeightfieldTileSource(std::shared_ptr<const Heightfield> field, int tileSize)
        : m_field(std::move(field)) {
        if (!m_field || m_field->empty()) {
            throw Error(ErrorCode::InvalidValue, "height tiles: the heightfield is empty");
        }
        m_info.name = "heightfield";
        m_info.width = m_field->width();
        m_info.height = m_field->height();
        m_info.spacing = m_field->spacing();
        m_info.origin = m_field->origin();
        m_info.georeference = m_field->georeference();
        m_info.heightRangeKnown = true;
        m_info.minHeight = m_field->minHeight();
        m_info.maxHeight = m_field->maxHeight();
        setTiling(tileSize);
    }

protected:
    void readPoints(int column0, int row0, int step, int count,
                    std::span<float> out) const override {
        const Heightfield& f = *m_field;
        for (int b = 0; b < count; ++b) {
            const int i = std::clamp(row0 + b * step, 0, f.height() - 1);
            float* to = out.data() + std::size_t(b) * std::size_t(count);
            for (int a = 0; a < count; ++a) {
                const int j = std::clamp(column0 + a * step, 0, f.width() - 1);
                to[a] = f.isHole(i, j) ? std::numeric_limits<float>::quiet_NaN() : f.sample(i, j);
            }
        }
    }

private:
    std::shared_ptr<const Heightfield> m_field;
};

// The island's noise evaluated at each grid point: any size, no memory but the tiles.
class IslandTileSource final : public HeightTileSource {
public:
    IslandTileSource(const IslandDesc& desc, int tileSize)
        : m_shape(desc) {
        m_info.name = "generated island";
        m_info.width = m_shape.width();
        m_info.height = m_shape.height();
        m_info.spacing = glm::vec2(m_shape.spacing());
        m_info.origin = glm::vec2(0.0f); // generateIsland's placement
        setTiling(tileSize);
        // The extremes of a 257^2 scan stand in for the field's: generateIsland normalises by
        // the exact ones, which only a pass over every sample finds.
        constexpr int kScan = 257;
        float low = std::numeric_limits<float>::max();
        float high = std::numeric_limits<float>::lowest();
        for (int b = 0; b < kScan; ++b) {
            for (int a = 0; a < kScan; ++a) {
                const float v = m_shape.at(float(a) * float(m_info.width - 1) / float(kScan - 1),
                                           float(b) * float(m_info.height - 1) / float(kScan - 1));
                low = std::min(low, v);
                high = std::max(high, v);
            }
        }
        m_mapping.scale = high > low ? (desc.maxHeight - desc.minHeight) / (high - low) : 0.0f;
        m_mapping.offset = desc.minHeight - low * m_mapping.scale;
        m_info.heightRangeKnown = true;
        m_info.minHeight = desc.minHeight;
        m_info.maxHeight = desc.maxHeight;
    }

protected:
    void readPoints(int column0, int row0, int step, int count,
                    std::span<float> out) const override {
        for (int b = 0; b < count; ++b) {
            const int i = std::clamp(row0 + b * step, 0, m_info.height - 1);
            float* to = out.data() + std::size_t(b) * std::size_t(count);
            for (int a = 0; a < count; ++a) {
                const int j = std::clamp(column0 + a * step, 0, m_info.width - 1);
                to[a] = m_mapping(m_shape.at(float(j), float(i)));
            }
        }
    }

private:
    detail::IslandShape m_shape;
    detail::HeightMapping m_mapping;
};

} // namespace

std::unique_ptr<HeightTileSource> HeightTileSource::open(const std::filesystem::path& path,
                                                         const HeightfieldDesc& desc,
                                                         int tileSize) {
    return std::make_unique<detail::FileHeightTileSource>(path, desc, tileSize);
}

std::unique_ptr<HeightTileSource>
HeightTileSource::fromHeightfield(std::shared_ptr<const Heightfield> field, int tileSize) {
    return std::make_unique<HeightfieldTileSource>(std::move(field), tileSize);
}

std::unique_ptr<HeightTileSource> HeightTileSource::island(const IslandDesc& desc, int tileSize) {
    return std::make_unique<IslandTileSource>(desc, tileSize);
}

void HeightTileSource::setTiling(int tileSize) {
    const int t = tileSize == 0 ? kDefaultTileSize : tileSize;
    if (t < 16 || t > 1024 || (t & (t - 1)) != 0) {
        throw Error(ErrorCode::InvalidValue, "height tiles of '" + m_info.name + "': tile size " +
                                                 std::to_string(tileSize) +
                                                 " is not a power of two in 16..1024 (or 0 for " +
                                                 std::to_string(kDefaultTileSize) + ")");
    }
    m_info.tileSize = t;
    const long long widest = std::max(m_info.width, m_info.height) - 1;
    int levels = 1;
    while ((static_cast<long long>(t) << (levels - 1)) < widest) {
        ++levels;
    }
    m_info.levels = levels;
}

HeightTile HeightTileSource::read(const HeightTileKey& key) const {
    const HeightTileSourceInfo& i = m_info;
    if (key.level < 0 || key.level >= i.levels || key.x < 0 || key.x >= i.tilesX(key.level) ||
        key.z < 0 || key.z >= i.tilesZ(key.level)) {
        throw Error(ErrorCode::InvalidValue,
                    "height tiles of '" + i.name + "': tile (level " + std::to_string(key.level) +
                        ", " + std::to_string(key.x) + ", " + std::to_string(key.z) +
                        ") is outside its " + std::to_string(i.levels) + " levels");
    }
    HeightTile tile;
    tile.key = key;
    tile.samples = i.tileSize + 3;
    tile.heights.resize(std::size_t(tile.samples) * std::size_t(tile.samples));
    const int step = HeightTileSourceInfo::step(key.level);
    readPoints((key.x * i.tileSize - 1) * step, (key.z * i.tileSize - 1) * step, step, tile.samples,
               tile.heights);
    float low = std::numeric_limits<float>::max();
    float high = std::numeric_limits<float>::lowest();
    for (int b = 0; b < tile.samples; ++b) {
        for (int a = 0; a < tile.samples; ++a) {
            const float h = tile.at(a, b);
            if (std::isnan(h)) {
                ++tile.holes;
            } else if (a >= 1 && b >= 1 && a <= i.tileSize + 1 && b <= i.tileSize + 1) {
                low = std::min(low, h);
                high = std::max(high, h);
            }
        }
    }
    tile.minHeight = low <= high ? low : 0.0f;
    tile.maxHeight = low <= high ? high : 0.0f;
    return tile;
}

} // namespace terrain
