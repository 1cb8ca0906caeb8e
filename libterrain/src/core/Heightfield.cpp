#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/HeightfieldSource.hpp>
#include <terrain/Image.hpp>

#include "core/DescCheck.hpp"
#include "core/GridNormal.hpp"
#include "core/HeightMapping.hpp"
#include "core/HoleFill.hpp"
#include "core/HugePages.hpp"
#include "core/ImageHeightSource.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace terrain {

namespace {

std::string inQuotes(std::string_view name) {
    return "'" + std::string(name) + "'";
}

std::string sizeText(long long w, long long h) {
    return std::to_string(w) + "x" + std::to_string(h);
}

// Refuses sizes before anything of that size is allocated.
void checkSize(long long w, long long h, std::size_t limit, std::string_view name) {
    if (w <= 0 || h <= 0) {
        throw Error(ErrorCode::BadData, "heightfield " + inQuotes(name) + ": size " +
                                            sizeText(w, h) +
                                            " is empty; a heightfield needs at least 2x2 samples");
    }
    if (w < 2 || h < 2) {
        throw Error(ErrorCode::BadData,
                    "heightfield " + inQuotes(name) + ": size " + sizeText(w, h) +
                        " is too small; a heightfield needs at least 2 samples along each side");
    }
    const auto samples = static_cast<unsigned long long>(w) * static_cast<unsigned long long>(h);
    if (samples > limit / sizeof(float)) {
        throw Error(ErrorCode::LimitExceeded,
                    "heightfield " + inQuotes(name) + ": size " + sizeText(w, h) + " needs " +
                        std::to_string(samples * sizeof(float)) +
                        " bytes, more than the limit of " + std::to_string(limit) +
                        " bytes (raise " + HeightfieldDesc::kMaxBytesSetting + ")");
    }
}

[[noreturn]] void throwNonFinite(std::string_view name, std::size_t index, int w, float value) {
    const std::size_t row = index / std::size_t(w);
    const std::size_t col = index % std::size_t(w);
    throw Error(ErrorCode::BadData, "heightfield " + inQuotes(name) + ": sample at row " +
                                        std::to_string(row) + ", column " + std::to_string(col) +
                                        " is " + (std::isnan(value) ? "NaN" : "infinite") +
                                        "; heights must be finite numbers");
}

// The raw samples' range over finite values and their holes; an infinite sample is an error.
struct RawScan {
    float min = std::numeric_limits<float>::max();
    float max = std::numeric_limits<float>::lowest();
    std::size_t holes = 0;
};

// Adds the samples raw[first, end) to `scan`; an infinite one is an error naming its place.
void scanInto(RawScan& scan, std::span<const float> raw, std::size_t first, std::size_t end,
              int width, std::string_view name) {
    for (std::size_t k = first; k < end; ++k) {
        const float v = raw[k];
        if (std::isnan(v)) {
            ++scan.holes;
        } else if (std::isinf(v)) {
            throwNonFinite(name, k, width, v);
        } else {
            scan.min = std::min(scan.min, v);
            scan.max = std::max(scan.max, v);
        }
    }
}

void checkSomeValid(const RawScan& scan, std::size_t count, std::string_view name) {
    if (scan.holes == count) {
        throw Error(ErrorCode::BadData,
                    "heightfield " + inQuotes(name) + ": every one of its " +
                        std::to_string(count) +
                        " samples is nodata or NaN; there is no terrain to draw");
    }
}

} // namespace

void HeightfieldDesc::validate() const {
    auto check = [](bool ok, const char* field, const std::string& what) {
        if (!ok) {
            // The configuration key, as a config file or --set spells it.
            throw Error(ErrorCode::InvalidValue,
                        std::string("terrain.heightfield.") + field + ": " + what);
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
    check(std::isfinite(verticalExaggeration) && verticalExaggeration > 0.0f,
          "verticalExaggeration",
          formatValue(verticalExaggeration) + " is invalid; use a positive factor (1: true scale)");
    check(band >= 0, "band",
          formatValue(band) + " is invalid; use a 1-based band number, or 0 for band 1");
    if (normalize) {
        check(std::isfinite(normalizedLow), "normalizedLow", "must be a finite number");
        check(std::isfinite(normalizedHigh) && normalizedHigh > normalizedLow, "normalizedHigh",
              formatValue(normalizedHigh) + " must be finite and above normalizedLow (" +
                  formatValue(normalizedLow) + ")");
    }
}

Heightfield Heightfield::build(std::vector<float> raw, const HeightfieldSourceInfo& info,
                               const HeightfieldDesc& desc, float rawMin, float rawMax,
                               std::size_t holes) {
    const RawScan scan{rawMin, rawMax, holes};
    checkSomeValid(scan, raw.size(), info.name);
    const detail::HeightMapping m =
        detail::resolveHeightMapping(desc, info.type, scan.min, scan.max, info.name);
    Heightfield field;
    field.m_width = info.width;
    field.m_height = info.height;
    detail::heightfieldPlacement(info, desc, field.m_spacing, field.m_origin);
    field.m_verticalScale = m.scale;
    field.m_offset = m.offset;
    field.m_exaggeration = desc.verticalExaggeration;
    field.m_sourceType = info.type;
    field.m_georeference = info.georeference;
    float lo = std::numeric_limits<float>::max();
    float hi = std::numeric_limits<float>::lowest();
    const float e = desc.verticalExaggeration;
    for (float& h : raw) {
        // NaN stays NaN through the mapping and min/max ignore it (comparisons with NaN fail).
        h = (h * m.scale + m.offset) * e;
        lo = h < lo ? h : lo;
        hi = h > hi ? h : hi;
    }
    field.m_minHeight = lo;
    field.m_maxHeight = hi;
    field.m_holeCount = scan.holes;
    if (scan.holes > 0) {
        field.m_holes = detail::hugePageVector<std::uint8_t>(raw.size());
        detail::fillHoles(raw, info.width, info.height, field.m_holes);
    }
    field.m_heights = std::move(raw);
    return field;
}

Heightfield Heightfield::load(const std::filesystem::path& path, const HeightfieldDesc& desc) {
    desc.validate();
    const std::unique_ptr<HeightfieldSource> source = HeightfieldSource::open(path, desc);
    return fromSource(*source, desc);
}

Heightfield Heightfield::fromSource(HeightfieldSource& source, const HeightfieldDesc& desc) {
    desc.validate();
    const HeightfieldSourceInfo& info = source.info();
    checkSize(info.width, info.height, desc.byteLimit(), info.name);
    const auto w = std::size_t(info.width);
    // The field's own samples in the end (build moves them in): on huge pages, which take most
    // of the cost of first writing them away (core/HugePages.hpp).
    std::vector<float> raw = detail::hugePageVector<float>(w * std::size_t(info.height));
    // Bands of rows, each scanned while it is still in the cache: one sweep over memory for
    // reading and checking instead of two.
    constexpr int kBandRows = 64;
    RawScan scan;
    for (int row = 0; row < info.height; row += kBandRows) {
        const int rows = std::min(kBandRows, info.height - row);
        const std::size_t first = std::size_t(row) * w;
        const std::size_t end = first + std::size_t(rows) * w;
        source.readRows(row, rows, std::span<float>(raw).subspan(first, end - first));
        scanInto(scan, raw, first, end, info.width, info.name);
    }
    return build(std::move(raw), info, desc, scan.min, scan.max, scan.holes);
}

Heightfield Heightfield::fromImage(const Image& image, const HeightfieldDesc& desc,
                                   std::string_view sourceName) {
    desc.validate();
    const std::unique_ptr<HeightfieldSource> source =
        detail::imageHeightSource(image, std::string(sourceName));
    return fromSource(*source, desc);
}

Heightfield Heightfield::fromSamples(int width, int height, std::span<const float> samples,
                                     const HeightfieldDesc& desc, std::string_view sourceName) {
    desc.validate();
    checkSize(width, height, desc.byteLimit(), sourceName);
    std::vector<float> copy = detail::hugePageVector<float>(samples.size());
    std::copy(samples.begin(), samples.end(), copy.begin());
    return fromSamples(width, height, std::move(copy), desc, sourceName);
}

Heightfield Heightfield::fromSamples(int width, int height, std::vector<float>&& samples,
                                     const HeightfieldDesc& desc, std::string_view sourceName) {
    desc.validate();
    checkSize(width, height, desc.byteLimit(), sourceName);
    const std::size_t count = std::size_t(width) * std::size_t(height);
    if (samples.size() != count) {
        throw Error(ErrorCode::BadData, "heightfield " + inQuotes(sourceName) + ": " +
                                            std::to_string(samples.size()) +
                                            " samples given for size " + sizeText(width, height) +
                                            ", which needs " + std::to_string(count));
    }
    HeightfieldSourceInfo info;
    info.name = std::string(sourceName);
    info.width = width;
    info.height = height;
    info.type = PixelType::F32;
    RawScan scan;
    scanInto(scan, samples, 0, samples.size(), width, sourceName);
    return build(std::move(samples), info, desc, scan.min, scan.max, scan.holes);
}

Heightfield Heightfield::fromWorldGrid(int width, int height, std::vector<float>&& heights,
                                       glm::vec2 spacing, glm::vec2 origin,
                                       std::optional<Georeference> georeference,
                                       std::string_view sourceName) {
    if (!(spacing.x > 0.0f && spacing.y > 0.0f)) {
        throw Error(ErrorCode::InvalidValue, "heightfield " + inQuotes(sourceName) +
                                                 ": its spacing must be positive along x and z");
    }
    Heightfield field = fromSamples(width, height, std::move(heights), {}, sourceName);
    field.m_spacing = spacing;
    field.m_origin = origin;
    field.m_georeference = std::move(georeference);
    return field;
}

glm::vec3 Heightfield::normal(int i, int j) const {
    // The arithmetic is exactly detail::writeVertexRows', so mesh normals equal these bit for bit.
    return detail::gridNormal(i, j, m_width, m_height, m_spacing.x, m_spacing.y,
                              [this](int a, int b) { return sample(a, b); });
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
    const glm::vec2 at = sampleAt(x, z);
    return heightAtSample(at.x, at.y);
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
    const glm::vec2 at = sampleAt(x, z);
    const Cell c = cellAt(at.x, at.y, m_width, m_height);
    const glm::vec3 top = glm::mix(normal(c.i, c.j), normal(c.i, c.j + 1), c.fj);
    const glm::vec3 bottom = glm::mix(normal(c.i + 1, c.j), normal(c.i + 1, c.j + 1), c.fj);
    return glm::normalize(glm::mix(top, bottom, c.fi));
}

} // namespace terrain
