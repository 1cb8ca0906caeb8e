#pragma once

#include <terrain/HeightTileSource.hpp>
#include <terrain/HeightfieldSource.hpp>

#include "core/HeightMapping.hpp"

#include <filesystem>
#include <memory>
#include <mutex>
#include <vector>

namespace terrain::detail {

// Tiles of a raster file through HeightfieldSource::readGridPoints. A HeightfieldSource is not
// thread-safe, so a GDAL raster gets one per thread that reads at once (a pool, opened as
// needed: opening is a header read); a plain image, decoded whole into memory by its one source,
// is read under a lock instead of decoded again per thread.
class FileHeightTileSource final : public HeightTileSource {
public:
    FileHeightTileSource(const std::filesystem::path& path, const HeightfieldDesc& desc,
                         int tileSize);

protected:
    void readPoints(int column0, int row0, int step, int count,
                    std::span<float> out) const override;

private:
    std::unique_ptr<HeightfieldSource> acquire() const;
    void release(std::unique_ptr<HeightfieldSource> source) const;

    std::filesystem::path m_path;
    HeightfieldDesc m_desc;
    HeightMapping m_mapping;
    bool m_shared = false; // one source for every thread, under m_mutex
    mutable std::mutex m_mutex;
    mutable std::vector<std::unique_ptr<HeightfieldSource>> m_pool;
};

} // namespace terrain::detail
