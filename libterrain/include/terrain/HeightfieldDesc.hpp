#pragma once

#include <cstddef>
#include <optional>

namespace terrain {

// How samples become world heights. "Zero means default" for the scales and the memory limit,
// because their defaults depend on the source's pixel type; the offset is optional instead, since
// zero is a meaningful offset.
//
// Per source type (a field left at zero or unset takes these):
// - U8 (8-bit BMP/PNG): verticalScale 5/255 per step, offset -2.4 (the reference: heights
//   -2.4..2.6);
// - U16 (16-bit PNG/TIFF): verticalScale 5/65535 per step, offset -2.4 (the same range);
// - F32 (float TIFF/EXR) and samples from memory: verticalScale 1, offset 0 (metres stay
//   metres).
// - georeferenced sources (read through GDAL): verticalScale 1, offset 0 on heights already in
//   metres (the file's vertical unit converted).
// height = (sample * verticalScale + offset) * verticalExaggeration, where sample is the integer
// step (0..255, 0..65535) or the float value as stored. NaN samples and the source's nodata value
// are holes (see Heightfield).
struct HeightfieldDesc {
    // World units between neighbouring samples along x and z of a plain image (default 0 ->
    // 0.05, the reference's terrainHorizontalScale). A georeferenced source's spacing comes from
    // its geotransform in metres; setting this for one is an error.
    float horizontalScale = 0.0f;
    // World units per integer step or per float unit (default 0 -> per source type, see above).
    float verticalScale = 0.0f;
    // World units added after scaling (default unset -> -2.4 for U8/U16, 0 for F32 and memory;
    // -2.4 is the reference's terrainOffset = waterLevel - 1.4).
    std::optional<float> offset = std::nullopt;
    // When true, the source's min..max is mapped linearly onto normalizedLow..normalizedHigh and
    // verticalScale/offset are not used (default false). A flat source, or one whose range is so
    // narrow that the scale would overflow a float, maps to normalizedLow.
    bool normalize = false;
    // World height of the source's lowest sample when normalize is true (default -2.4).
    float normalizedLow = -2.4f;
    // World height of the source's highest sample when normalize is true (default 2.6).
    float normalizedHigh = 2.6f;
    // Multiplies every height after the mapping above, e.g. 2 to double the relief (default 1).
    float verticalExaggeration = 1.0f;
    // Raster band of a GDAL source, 1-based (default 0 -> band 1; a file whose bands are colours,
    // such as an RGB photo, must name one).
    int band = 0;
    // Largest accepted height storage, width * height * 4 bytes (default 0 -> 4 GiB, a 32768^2
    // field). Checked before anything of that size is allocated.
    std::size_t maxBytes = 0;

    // Default of maxBytes.
    static constexpr std::size_t kDefaultMaxBytes = std::size_t(4) << 30;
    // The limit maxBytes sets: itself, or its default where it is 0.
    std::size_t byteLimit() const { return maxBytes == 0 ? kDefaultMaxBytes : maxBytes; }
    // Default of horizontalScale.
    static constexpr float kDefaultHorizontalScale = 0.05f;
    // Where maxBytes is set, named by errors that refuse a size.
    static constexpr const char* kMaxBytesSetting =
        "terrain.heightfield.maxBytes, HeightfieldDesc::maxBytes";
    // Default offset for integer sources.
    static constexpr float kDefaultIntegerOffset = -2.4f;

    // Throws Error naming the field by its configuration key (terrain.heightfield.verticalScale)
    // when a value is negative, not finite, the exaggeration is not positive, the band is
    // negative, or the normalised range is empty or inverted.
    void validate() const;
};

} // namespace terrain
