#include "core/FileHeightTileSource.hpp"

#include <terrain/Error.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace terrain::detail {

FileHeightTileSource::FileHeightTileSource(const std::filesystem::path& path,
                                           const HeightfieldDesc& desc, int tileSize)
    : m_path(path)
    , m_desc(desc) {
    desc.validate();
    if (desc.normalize) {
        throw Error(ErrorCode::InvalidValue,
                    "terrain.heightfield.normalize: '" + path.string() +
                        "' is read a tile at a time, so its range is not known before every "
                        "sample is read; map its samples with verticalScale and offset instead");
    }
    std::unique_ptr<HeightfieldSource> first = HeightfieldSource::open(path, desc);
    const HeightfieldSourceInfo& source = first->info();
    m_info.name = source.name;
    m_info.width = source.width;
    m_info.height = source.height;
    m_info.georeference = source.georeference;
    m_shared = !source.georeference;
    heightfieldPlacement(source, desc, m_info.spacing, m_info.origin);
    setTiling(tileSize);
    // The top level's tile, when the overviews make it cheap: read now, so that a raster that
    // cannot be read fails here rather than in a worker, and for an estimate of the range. Without
    // such overviews it would read the whole raster, which is what tiles are there to avoid.
    const int step = HeightTileSourceInfo::step(m_info.levels - 1);
    float low = 0.0f;
    float high = 0.0f;
    if (step <= 2 * first->overviewStep()) {
        const int count = m_info.tileSize + 3;
        std::vector<float> raw(std::size_t(count) * std::size_t(count));
        first->readGridPoints(-step, -step, step, count, count, raw);
        low = std::numeric_limits<float>::max();
        high = std::numeric_limits<float>::lowest();
        for (float v : raw) {
            if (std::isinf(v)) {
                throw Error(ErrorCode::BadData, "heightfield '" + m_info.name +
                                                    "': its overview holds an infinite sample; "
                                                    "heights must be finite numbers");
            }
            if (!std::isnan(v)) {
                low = std::min(low, v);
                high = std::max(high, v);
            }
        }
        if (low > high) {
            low = high = 0.0f;
        }
        m_info.heightRangeKnown = true;
    }
    // With the range unknown the mapping's float-range check has nothing to check; every tile's
    // heights are checked as they are read instead.
    m_mapping = resolveHeightMapping(desc, source.type, low, high, m_info.name);
    m_info.minHeight = m_info.heightRangeKnown ? m_mapping(low) : 0.0f;
    m_info.maxHeight = m_info.heightRangeKnown ? m_mapping(high) : 0.0f;
    m_pool.push_back(std::move(first));
}

std::unique_ptr<HeightfieldSource> FileHeightTileSource::acquire() const {
    {
        const std::lock_guard lock(m_mutex);
        if (!m_pool.empty()) {
            std::unique_ptr<HeightfieldSource> source = std::move(m_pool.back());
            m_pool.pop_back();
            return source;
        }
    }
    return HeightfieldSource::open(m_path, m_desc);
}

void FileHeightTileSource::release(std::unique_ptr<HeightfieldSource> source) const {
    const std::lock_guard lock(m_mutex);
    m_pool.push_back(std::move(source));
}

void FileHeightTileSource::readPoints(int column0, int row0, int step, int count,
                                      std::span<float> out) const {
    if (m_shared) {
        const std::lock_guard lock(m_mutex);
        m_pool.front()->readGridPoints(column0, row0, step, count, count, out);
    } else {
        // Back into the pool whether the read succeeds or throws.
        struct Lease {
            const FileHeightTileSource& owner;
            std::unique_ptr<HeightfieldSource> source;
            ~Lease() { owner.release(std::move(source)); }
        } lease{*this, acquire()};
        lease.source->readGridPoints(column0, row0, step, count, count, out);
    }
    for (float& v : out) {
        // NaN stays NaN; an infinite sample, or one the mapping takes beyond the float range,
        // would poison normals and bounds.
        const float raw = v;
        v = m_mapping(v);
        if (std::isinf(v)) {
            throw Error(ErrorCode::BadData,
                        "heightfield '" + m_info.name + "': a sample near column " +
                            std::to_string(std::max(column0, 0)) + ", row " +
                            std::to_string(std::max(row0, 0)) +
                            (std::isinf(raw) ? " is infinite; heights must be finite numbers"
                                             : " is mapped beyond the float range by "
                                               "terrain.heightfield.verticalScale and offset; "
                                               "use a smaller scale"));
        }
    }
}

} // namespace terrain::detail
