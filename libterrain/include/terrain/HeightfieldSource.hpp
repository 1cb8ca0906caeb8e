#pragma once

#include <terrain/Georeference.hpp>
#include <terrain/HeightfieldDesc.hpp>
#include <terrain/PixelType.hpp>

#include <glm/vec2.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace terrain {

// What a HeightfieldSource knows before any sample is read.
struct HeightfieldSourceInfo {
    // The source's name in messages (usually its path).
    std::string name{};
    // Samples per row and number of rows.
    int width = 0;
    int height = 0;
    // What raw samples are, which chooses the default vertical mapping of HeightfieldDesc: U8 and
    // U16 are integer steps of a plain image, F32 float values (metres for a georeferenced
    // source).
    PixelType type = PixelType::F32;
    // Metres between samples along x (east) and z (south) for a georeferenced source; (0, 0) for
    // a plain image, whose spacing is HeightfieldDesc::horizontalScale.
    glm::dvec2 spacing{0.0};
    // Set for a georeferenced source: its placement on the Earth.
    std::optional<Georeference> georeference{};
};

// The one seam between decoders and everything above them: a heightfield's samples, whichever
// library read them. open() picks GDAL for files that carry a geotransform or a CRS (GeoTIFF,
// COG, SRTM .hgt, ESRI ASCII grid, VRT, netCDF, ...) and OpenImageIO for plain images.
class HeightfieldSource {
public:
    virtual ~HeightfieldSource() = default;

    // Opens `path` and reads its header (no samples yet). `desc.band` chooses the raster band of
    // a GDAL source; `desc.maxBytes` is checked against the header's size. Throws Error naming
    // the file and the problem.
    static std::unique_ptr<HeightfieldSource> open(const std::filesystem::path& path,
                                                   const HeightfieldDesc& desc = {});

    const HeightfieldSourceInfo& info() const { return m_info; }

    // Reads rows [firstRow, firstRow + rowCount), north (row 0 of the grid) first, width()
    // samples each, into out (rowCount * width floats): raw values as info().type says, NaN
    // where the source has no data. Throws Error naming the source when the read fails.
    virtual void readRows(int firstRow, int rowCount, std::span<float> out) = 0;

    // Reads a decimated window: out[b * columns + a] (columns * rows floats) is the height at grid
    // point (column0 + a * step, row0 + b * step), each clamped into the grid, raw as readRows
    // gives them, NaN at holes. Steps of 1 read the samples themselves. For a larger step a
    // source with overviews (a COG, a tiled GeoTIFF with overviews) interpolates the finest
    // overview whose pixels are at most `step` samples apart, bilinearly between pixel centres,
    // so a coarse window costs about as much as a fine one; a source without them reads the
    // rows it needs. A hole in the overview is a hole where the nearer pixels are holes.
    // Throws Error naming the source when the read fails. Not thread-safe: one source per
    // thread (open() is cheap).
    virtual void readGridPoints(int column0, int row0, int step, int columns, int rows,
                                std::span<float> out);
    // The largest step readGridPoints serves from an overview at about the cost of its points
    // (1 for a source without overviews, where a step of s reads s^2 times as many samples).
    virtual int overviewStep() const { return 1; }

protected:
    HeightfieldSourceInfo m_info;
};

} // namespace terrain
