#include "core/HeightMapping.hpp"

#include <terrain/Error.hpp>
#include <terrain/HeightfieldSource.hpp>

#include "core/DescCheck.hpp"

#include <cmath>
#include <string>

namespace terrain::detail {

namespace {

// Heights are finite when the extremes are: the mapping is linear with a scale >= 0, and its
// float arithmetic (the same expression as Heightfield::build's) is monotonic. A large user
// verticalScale on a float source could otherwise give infinite heights without a word.
HeightMapping checkedMapping(HeightMapping m, const HeightfieldDesc& desc, float rawMin,
                             float rawMax, std::string_view name) {
    const float low = (rawMin * m.scale + m.offset) * desc.verticalExaggeration;
    const float high = (rawMax * m.scale + m.offset) * desc.verticalExaggeration;
    if (!std::isfinite(low) || !std::isfinite(high) || !std::isfinite(high - low)) {
        const std::string setting =
            desc.normalize
                ? "normalizedLow " + formatValue(desc.normalizedLow) + " and normalizedHigh " +
                      formatValue(desc.normalizedHigh)
                : "verticalScale " + formatValue(m.scale) + " and offset " + formatValue(m.offset);
        const std::string exaggeration =
            desc.verticalExaggeration == 1.0f
                ? std::string()
                : " with verticalExaggeration " + formatValue(desc.verticalExaggeration);
        throw Error(ErrorCode::InvalidValue, "heightfield '" + std::string(name) + "': " + setting +
                                                 exaggeration + " map the samples " +
                                                 formatValue(rawMin) + ".." + formatValue(rawMax) +
                                                 " beyond the float range; use a smaller scale");
    }
    return m;
}

// The desc resolved against the source type and, for normalize, the source's raw range.
HeightMapping mappingFor(const HeightfieldDesc& desc, PixelType type, float rawMin, float rawMax) {
    if (desc.normalize) {
        const float span = rawMax - rawMin;
        float scale = span > 0.0f ? (desc.normalizedHigh - desc.normalizedLow) / span : 0.0f;
        // A span so small (a few denormals) or a target range so wide that the scale overflows
        // counts as flat: an infinite scale would make every height inf or NaN (0 * inf).
        if (!std::isfinite(scale)) {
            scale = 0.0f;
        }
        return {scale, desc.normalizedLow - rawMin * scale, desc.verticalExaggeration};
    }
    float defaultScale = 1.0f;
    float defaultOffset = 0.0f;
    if (type == PixelType::U8) {
        defaultScale = 5.0f / 255.0f;
        defaultOffset = HeightfieldDesc::kDefaultIntegerOffset;
    } else if (type == PixelType::U16) {
        defaultScale = 5.0f / 65535.0f;
        defaultOffset = HeightfieldDesc::kDefaultIntegerOffset;
    }
    return {desc.verticalScale == 0.0f ? defaultScale : desc.verticalScale,
            desc.offset.value_or(defaultOffset), desc.verticalExaggeration};
}

} // namespace

HeightMapping resolveHeightMapping(const HeightfieldDesc& desc, PixelType type, float rawMin,
                                   float rawMax, std::string_view name) {
    return checkedMapping(mappingFor(desc, type, rawMin, rawMax), desc, rawMin, rawMax, name);
}

void heightfieldPlacement(const HeightfieldSourceInfo& info, const HeightfieldDesc& desc,
                          glm::vec2& spacing, glm::vec2& origin) {
    if (!info.georeference) {
        const float s = desc.horizontalScale == 0.0f ? HeightfieldDesc::kDefaultHorizontalScale
                                                     : desc.horizontalScale;
        spacing = {s, s};
        origin = {0.0f, 0.0f};
        return;
    }
    if (desc.horizontalScale != 0.0f) {
        throw Error(ErrorCode::InvalidValue,
                    "terrain.heightfield.horizontalScale: '" + info.name + "'" +
                        " is georeferenced, so its spacing comes from its geotransform (" +
                        formatValue(info.spacing.x) + " x " + formatValue(info.spacing.y) +
                        " m); leave horizontalScale at 0 for it");
    }
    spacing = glm::vec2(info.spacing);
    origin = -0.5f * glm::vec2(float(double(info.width - 1) * info.spacing.x),
                               float(double(info.height - 1) * info.spacing.y));
}

} // namespace terrain::detail
