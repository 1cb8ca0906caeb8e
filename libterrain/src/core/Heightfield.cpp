#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/Image.hpp>

#include "core/DescCheck.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace terrain {

namespace {

std::string quoted(std::string_view name) {
    return "'" + std::string(name) + "'";
}

// Where the size limits come from, in the configuration and in the API.
constexpr const char* kMaxBytesSetting = "terrain.heightfield.maxBytes, HeightfieldDesc::maxBytes";

std::string sizeText(long long w, long long h) {
    return std::to_string(w) + "x" + std::to_string(h);
}

// Refuses sizes before anything of that size is allocated.
void checkSize(long long w, long long h, std::size_t maxBytes, std::string_view name) {
    if (w <= 0 || h <= 0) {
        throw Error("heightfield " + quoted(name) + ": size " + sizeText(w, h) +
                    " is empty; a heightfield needs at least 2x2 samples");
    }
    if (w < 2 || h < 2) {
        throw Error("heightfield " + quoted(name) + ": size " + sizeText(w, h) +
                    " is too small; a heightfield needs at least 2 samples along each side");
    }
    const std::size_t limit = maxBytes == 0 ? HeightfieldDesc::kDefaultMaxBytes : maxBytes;
    const auto samples = static_cast<unsigned long long>(w) * static_cast<unsigned long long>(h);
    if (samples > limit / sizeof(float)) {
        throw Error("heightfield " + quoted(name) + ": size " + sizeText(w, h) + " needs " +
                    std::to_string(samples * sizeof(float)) + " bytes, more than the limit of " +
                    std::to_string(limit) + " bytes (raise " + kMaxBytesSetting + ")");
    }
}

[[noreturn]] void throwNonFinite(std::string_view name, std::size_t index, int w, float value) {
    const std::size_t row = index / std::size_t(w);
    const std::size_t col = index % std::size_t(w);
    throw Error("heightfield " + quoted(name) + ": sample at row " + std::to_string(row) +
                ", column " + std::to_string(col) + " is " +
                (std::isnan(value) ? "NaN" : "infinite") + "; heights must be finite numbers");
}

struct Mapping {
    float scale;
    float offset;
};

// Heights are finite when the extremes are: the mapping is linear with a scale >= 0, and its
// float arithmetic (the same expression as Heightfield::build's) is monotonic. A large user
// verticalScale on a float source could otherwise give infinite heights without a word.
Mapping checkedMapping(Mapping m, const HeightfieldDesc& desc, float rawMin, float rawMax,
                       std::string_view name) {
    const float low = rawMin * m.scale + m.offset;
    const float high = rawMax * m.scale + m.offset;
    if (!std::isfinite(low) || !std::isfinite(high) || !std::isfinite(high - low)) {
        using detail::formatValue;
        const std::string setting =
            desc.normalize
                ? "normalizedLow " + formatValue(desc.normalizedLow) + " and normalizedHigh " +
                      formatValue(desc.normalizedHigh)
                : "verticalScale " + formatValue(m.scale) + " and offset " + formatValue(m.offset);
        throw Error("heightfield " + quoted(name) + ": " + setting + " map the samples " +
                    formatValue(rawMin) + ".." + formatValue(rawMax) +
                    " beyond the float range; use a smaller scale");
    }
    return m;
}

// The desc resolved against the source type and, for normalize, the source's raw range.
Mapping mappingFor(const HeightfieldDesc& desc, PixelType type, float rawMin, float rawMax) {
    if (desc.normalize) {
        const float span = rawMax - rawMin;
        float scale = span > 0.0f ? (desc.normalizedHigh - desc.normalizedLow) / span : 0.0f;
        // A span so small (a few denormals) or a target range so wide that the scale overflows
        // counts as flat: an infinite scale would make every height inf or NaN (0 * inf).
        if (!std::isfinite(scale)) {
            scale = 0.0f;
        }
        return {scale, desc.normalizedLow - rawMin * scale};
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
            desc.offset.value_or(defaultOffset)};
}

// The mapping of the source named `name`, whose samples span rawMin..rawMax; throws when it
// would give heights beyond the float range.
Mapping resolveMapping(const HeightfieldDesc& desc, PixelType type, float rawMin, float rawMax,
                       std::string_view name) {
    return checkedMapping(mappingFor(desc, type, rawMin, rawMax), desc, rawMin, rawMax, name);
}

float resolvedHorizontalScale(const HeightfieldDesc& desc) {
    return desc.horizontalScale == 0.0f ? HeightfieldDesc::kDefaultHorizontalScale
                                        : desc.horizontalScale;
}

// Gathers the first channel into floats (raw steps for integer types), tracking the raw range.
template <typename T>
std::vector<float> firstChannel(std::span<const T> pixels, std::size_t count, int channels,
                                float& rawMin, float& rawMax) {
    std::vector<float> out(count);
    T lo = std::numeric_limits<T>::max();
    T hi = std::numeric_limits<T>::lowest();
    for (std::size_t k = 0; k < count; ++k) {
        const T v = pixels[k * std::size_t(channels)];
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        out[k] = float(v);
    }
    rawMin = float(lo);
    rawMax = float(hi);
    return out;
}

// Float samples: the first non-finite one is reported with its coordinates.
std::vector<float> firstChannelChecked(std::span<const float> pixels, std::size_t count,
                                       int channels, int width, std::string_view name,
                                       float& rawMin, float& rawMax) {
    std::vector<float> out(count);
    float lo = std::numeric_limits<float>::max();
    float hi = std::numeric_limits<float>::lowest();
    for (std::size_t k = 0; k < count; ++k) {
        const float v = pixels[k * std::size_t(channels)];
        if (!std::isfinite(v)) {
            throwNonFinite(name, k, width, v);
        }
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        out[k] = v;
    }
    rawMin = lo;
    rawMax = hi;
    return out;
}

} // namespace

void HeightfieldDesc::validate() const {
    auto check = [](bool ok, const char* field, const std::string& what) {
        if (!ok) {
            // The configuration key, as a config file or --set spells it.
            throw Error(std::string("terrain.heightfield.") + field + ": " + what);
        }
    };
    using detail::formatValue;
    check(std::isfinite(horizontalScale) && horizontalScale >= 0.0f, "horizontalScale",
          formatValue(horizontalScale) +
              " is invalid; use a positive world distance between samples, or 0 for 0.05");
    check(std::isfinite(verticalScale) && verticalScale >= 0.0f, "verticalScale",
          formatValue(verticalScale) +
              " is invalid; use a positive scale, or 0 for the source type's default");
    check(!offset || std::isfinite(*offset), "offset", "must be a finite number");
    if (normalize) {
        check(std::isfinite(normalizedLow), "normalizedLow", "must be a finite number");
        check(std::isfinite(normalizedHigh) && normalizedHigh > normalizedLow, "normalizedHigh",
              formatValue(normalizedHigh) + " must be finite and above normalizedLow (" +
                  formatValue(normalizedLow) + ")");
    }
}

Heightfield Heightfield::build(int width, int height, std::vector<float> heights, float hScale,
                               float vScale, float offset, PixelType type) {
    Heightfield field;
    field.m_width = width;
    field.m_height = height;
    field.m_horizontalScale = hScale;
    field.m_verticalScale = vScale;
    field.m_offset = offset;
    field.m_sourceType = type;
    float lo = std::numeric_limits<float>::max();
    float hi = std::numeric_limits<float>::lowest();
    for (float& h : heights) {
        h = h * vScale + offset;
        lo = std::min(lo, h);
        hi = std::max(hi, h);
    }
    field.m_minHeight = lo;
    field.m_maxHeight = hi;
    field.m_heights = std::move(heights);
    return field;
}

Heightfield Heightfield::load(const std::filesystem::path& path, const HeightfieldDesc& desc) {
    desc.validate();
    // A decoded image has at most 16 bytes per pixel (4 float channels), the heights 4: allow the
    // decode 4x the height limit. The pixel limit is the heights' own: an 8-bit grey header that
    // claims 100000x100000 is 10 GB decoded but 40 GB of heights, and must be refused before the
    // decode allocates anything.
    const std::size_t limit =
        desc.maxBytes == 0 ? HeightfieldDesc::kDefaultMaxBytes : desc.maxBytes;
    const std::size_t imageLimit =
        limit > std::numeric_limits<std::size_t>::max() / 4 ? limit : limit * 4;
    const Image image = Image::load(path, ImageLoadOptions{.maxBytes = imageLimit,
                                                           .maxPixels = limit / sizeof(float),
                                                           .limitSetting = kMaxBytesSetting});
    return fromImage(image, desc, path.string());
}

Heightfield Heightfield::fromImage(const Image& image, const HeightfieldDesc& desc,
                                   std::string_view sourceName) {
    desc.validate();
    const int w = image.width();
    const int h = image.height();
    checkSize(w, h, desc.maxBytes, sourceName);
    const std::size_t count = std::size_t(w) * std::size_t(h);
    const int channels = image.channels();
    float rawMin = 0.0f;
    float rawMax = 0.0f;
    std::vector<float> raw;
    switch (image.pixelType()) {
    case PixelType::U8:
        raw = firstChannel<std::uint8_t>(image.u8(), count, channels, rawMin, rawMax);
        break;
    case PixelType::U16:
        raw = firstChannel<std::uint16_t>(image.u16(), count, channels, rawMin, rawMax);
        break;
    case PixelType::F32:
        raw = firstChannelChecked(image.f32(), count, channels, w, sourceName, rawMin, rawMax);
        break;
    }
    const Mapping m = resolveMapping(desc, image.pixelType(), rawMin, rawMax, sourceName);
    return build(w, h, std::move(raw), resolvedHorizontalScale(desc), m.scale, m.offset,
                 image.pixelType());
}

Heightfield Heightfield::fromSamples(int width, int height, std::span<const float> samples,
                                     const HeightfieldDesc& desc, std::string_view sourceName) {
    desc.validate();
    checkSize(width, height, desc.maxBytes, sourceName);
    return fromSamples(width, height, std::vector<float>(samples.begin(), samples.end()), desc,
                       sourceName);
}

Heightfield Heightfield::fromSamples(int width, int height, std::vector<float>&& samples,
                                     const HeightfieldDesc& desc, std::string_view sourceName) {
    desc.validate();
    checkSize(width, height, desc.maxBytes, sourceName);
    const std::size_t count = std::size_t(width) * std::size_t(height);
    if (samples.size() != count) {
        throw Error("heightfield " + quoted(sourceName) + ": " + std::to_string(samples.size()) +
                    " samples given for size " + sizeText(width, height) + ", which needs " +
                    std::to_string(count));
    }
    float rawMin = std::numeric_limits<float>::max();
    float rawMax = std::numeric_limits<float>::lowest();
    for (std::size_t k = 0; k < count; ++k) {
        const float v = samples[k];
        if (!std::isfinite(v)) {
            throwNonFinite(sourceName, k, width, v);
        }
        rawMin = std::min(rawMin, v);
        rawMax = std::max(rawMax, v);
    }
    const Mapping m = resolveMapping(desc, PixelType::F32, rawMin, rawMax, sourceName);
    return build(width, height, std::move(samples), resolvedHorizontalScale(desc), m.scale,
                 m.offset, PixelType::F32);
}

glm::vec3 Heightfield::normal(int i, int j) const {
    // The arithmetic is exactly detail::writeVertexRows', so mesh normals equal these bit for bit.
    const float invDx1 = 1.0f / m_horizontalScale;
    const int iu = i > 0 ? i - 1 : i;
    const int id = i < m_height - 1 ? i + 1 : i;
    const float invDz = 1.0f / (float(id - iu) * m_horizontalScale);
    float dx = 0.0f;
    if (j == 0) {
        dx = (sample(i, 1) - sample(i, 0)) * invDx1;
    } else if (j == m_width - 1) {
        dx = (sample(i, j) - sample(i, j - 1)) * invDx1;
    } else {
        dx = (sample(i, j + 1) - sample(i, j - 1)) * (0.5f * invDx1);
    }
    const float dz = (sample(id, j) - sample(iu, j)) * invDz;
    const float inv = 1.0f / std::sqrt(dx * dx + dz * dz + 1.0f);
    return {-dx * inv, inv, -dz * inv};
}

namespace {

// Continuous sample coordinates of a world point, clamped into the field; the cell's top-left
// sample and the fractions inside it. NaN maps to 0 so a per-frame query never misbehaves.
struct Cell {
    int i;
    int j;
    float fi;
    float fj;
};

Cell cellAt(float u, float v, int w, int h) {
    u = u >= 0.0f ? std::min(u, float(w - 1)) : 0.0f;
    v = v >= 0.0f ? std::min(v, float(h - 1)) : 0.0f;
    const int j = std::min(int(u), w - 2);
    const int i = std::min(int(v), h - 2);
    return {i, j, v - float(i), u - float(j)};
}

} // namespace

float Heightfield::heightAt(float x, float z) const {
    return heightAtSample(x / m_horizontalScale, z / m_horizontalScale);
}

float Heightfield::heightAtSample(float u, float v) const {
    if (empty()) {
        return 0.0f;
    }
    const Cell c = cellAt(u, v, m_width, m_height);
    const float h00 = sample(c.i, c.j);
    const float h01 = sample(c.i, c.j + 1);
    const float h10 = sample(c.i + 1, c.j);
    const float h11 = sample(c.i + 1, c.j + 1);
    // a * (1 - f) + b * f is exact at both ends, so integer coordinates give the sample itself,
    // also on the last row and column.
    const float top = h00 * (1.0f - c.fj) + h01 * c.fj;
    const float bottom = h10 * (1.0f - c.fj) + h11 * c.fj;
    return top * (1.0f - c.fi) + bottom * c.fi;
}

glm::vec3 Heightfield::normalAt(float x, float z) const {
    if (empty()) {
        return {0.0f, 1.0f, 0.0f};
    }
    const Cell c = cellAt(x / m_horizontalScale, z / m_horizontalScale, m_width, m_height);
    const glm::vec3 top = glm::mix(normal(c.i, c.j), normal(c.i, c.j + 1), c.fj);
    const glm::vec3 bottom = glm::mix(normal(c.i + 1, c.j), normal(c.i + 1, c.j + 1), c.fj);
    return glm::normalize(glm::mix(top, bottom, c.fi));
}

} // namespace terrain
